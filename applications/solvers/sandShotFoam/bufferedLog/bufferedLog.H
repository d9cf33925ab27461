/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::bufferedLog

Description
    Holds the process's standard output (OpenFOAM's Info, Pout) and writes
    it out at the end of a time step once flushInterval seconds of wall
    time have passed since the last write, instead of at every endl.

    Why: under mpirun the ranks' standard output is a pseudo-terminal that
    mpirun reads and copies to the log. Each endl is a write that wakes
    mpirun; on a machine with a core a rank, mpirun then takes a core from
    a rank, and the other rank waits for it at the next reduction. On the
    default chamber on 2 ranks (about ten flushes and 2.7 kB of log a
    step) that cost a fifth of the wall time. Written a few times a second
    the log costs nothing measurable, on one rank or many.

    Nothing is lost or reordered when the run fails: std::cerr (where
    OpenFOAM's FatalError, the signal handlers' stack traces and Perr go)
    is tied to a stream that first writes out everything held; the holder
    writes it out when the process exits or the object goes, and on
    SIGTERM (mpirun stopping the ranks after another one failed) and
    SIGINT before the handler that was there before.

SourceFiles
    bufferedLog.C

\*---------------------------------------------------------------------------*/

#ifndef bufferedLog_H
#define bufferedLog_H

#include <chrono>
#include <ostream>
#include <streambuf>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class bufferedLog Declaration
\*---------------------------------------------------------------------------*/

class bufferedLog
:
    public std::streambuf
{
    // Private Data

        //- std::cout's own buffer, where the held output goes
        std::streambuf* target_;

        //- What std::cerr was tied to before
        std::ostream* cerrTie_;

        //- Wall seconds between writes at the ends of time steps
        double flushInterval_;

        //- The output held since the last write
        std::string held_;

        //- When the held output was last written
        std::chrono::steady_clock::time_point lastWrite_;


    //- The stream std::cerr is tied to: flushing it writes the log out
    class flushOnError
    :
        public std::streambuf
    {
        bufferedLog& log_;

    protected:

        int sync() override;

    public:

        explicit flushOnError(bufferedLog& log)
        :
            log_(log)
        {}
    };

    flushOnError errorBuffer_;
    std::ostream errorTie_;


protected:

    // std::streambuf interface: hold everything, write nothing at endl

        int_type overflow(int_type c) override;

        std::streamsize xsputn(const char* s, std::streamsize n) override;

        int sync() override;


public:

    // Constructors

        //- Take over std::cout; flushInterval in wall seconds (0 keeps the
        //  output's own flushing: every endl)
        explicit bufferedLog(const double flushInterval);

        //- No copy
        bufferedLog(const bufferedLog&) = delete;
        void operator=(const bufferedLog&) = delete;


    //- Destructor: writes out what is held and gives std::cout back
    ~bufferedLog() override;


    // Member Functions

        //- At the end of a time step: write out if flushInterval has passed
        void endStep();

        //- Write out everything held now
        void writeOut();

        //- Write what is held straight to a file descriptor (from a signal
        //  handler: std::cout's buffer is bypassed, nothing is cleared)
        void writeOutRaw(const int fd) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
