/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives

Description
    Unit tests of the solver's log holder (bufferedLog.H): endl does not
    write the log out; the end of a time step writes it once the interval
    has passed; an error written to std::cerr finds everything logged
    before it already written out (no line lost or reordered when the run
    fails); a signal's handler writes the held log to the descriptor; the
    destructor writes out the rest and gives std::cout back;
    an interval of 0 leaves std::cout alone.
\*---------------------------------------------------------------------------*/

#include "bufferedLog.H"

#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace
{

// std::cout and std::cerr into strings for a test's life
class capturedStreams
{
    std::streambuf* coutWas_;
    std::streambuf* cerrWas_;

public:

    std::stringbuf out;
    std::stringbuf err;

    capturedStreams()
    :
        coutWas_(std::cout.rdbuf(&out)),
        cerrWas_(std::cerr.rdbuf(&err))
    {}

    ~capturedStreams()
    {
        std::cout.rdbuf(coutWas_);
        std::cerr.rdbuf(cerrWas_);
    }
};

// A std::cerr buffer that records how much of the log had been written out
// when the error's first character arrived
class errorWitness
:
    public std::stringbuf
{
    const std::stringbuf& log_;

protected:

    int_type overflow(int_type c) override
    {
        note();
        return std::stringbuf::overflow(c);
    }

    std::streamsize xsputn(const char* s, std::streamsize n) override
    {
        note();
        return std::stringbuf::xsputn(s, n);
    }

    void note()
    {
        if (logAtError.empty())
        {
            logAtError = log_.str() + "|";
        }
    }

public:

    std::string logAtError;

    explicit errorWitness(const std::stringbuf& log)
    :
        log_(log)
    {}
};

} // End anonymous namespace


TEST(bufferedLog, endlDoesNotWriteOut)
{
    capturedStreams streams;
    Foam::bufferedLog log(3600);

    std::cout << "Time = 0.001" << std::endl << "progress" << std::endl;
    EXPECT_EQ(streams.out.str(), "");

    log.endStep();  // an hour has not passed
    EXPECT_EQ(streams.out.str(), "");
}


TEST(bufferedLog, endOfStepWritesOutOnceTheIntervalHasPassed)
{
    capturedStreams streams;
    Foam::bufferedLog log(1e-9);

    std::cout << "Time = 0.001" << std::endl;
    log.endStep();
    EXPECT_EQ(streams.out.str(), "Time = 0.001\n");

    std::cout << "Time = 0.002\n";
    log.endStep();
    EXPECT_EQ(streams.out.str(), "Time = 0.001\nTime = 0.002\n");
}


TEST(bufferedLog, anErrorFindsTheLogWrittenOut)
{
    capturedStreams streams;
    errorWitness witness(streams.out);
    std::cerr.rdbuf(&witness);
    {
        Foam::bufferedLog log(3600);

        std::cout << "progress: t = 0.1 s" << std::endl;
        std::cerr << "--> FOAM FATAL ERROR" << std::endl;
        std::cout << "after" << std::endl;

        EXPECT_EQ(witness.logAtError, "progress: t = 0.1 s\n|");
        EXPECT_EQ(witness.str(), "--> FOAM FATAL ERROR\n");
        EXPECT_EQ(streams.out.str(), "progress: t = 0.1 s\n");
    }
    std::cerr.rdbuf(&streams.err);
    EXPECT_EQ(streams.out.str(), "progress: t = 0.1 s\nafter\n");
}


TEST(bufferedLog, aSignalWritesTheHeldLogToTheDescriptor)
{
    capturedStreams streams;
    Foam::bufferedLog log(3600);
    std::cout << "Time = 0.25" << std::endl;

    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    log.writeOutRaw(fds[1]);
    close(fds[1]);
    char got[64] = {};
    const ssize_t n = read(fds[0], got, sizeof(got) - 1);
    close(fds[0]);
    EXPECT_EQ(std::string(got, n > 0 ? std::size_t(n) : 0), "Time = 0.25\n");
}


TEST(bufferedLog, destructorWritesOutAndGivesCoutBack)
{
    capturedStreams streams;
    std::streambuf* const before = std::cout.rdbuf();
    {
        Foam::bufferedLog log(3600);
        EXPECT_NE(std::cout.rdbuf(), before);
        std::cout << "End" << std::endl;
        EXPECT_EQ(streams.out.str(), "");
    }
    EXPECT_EQ(std::cout.rdbuf(), before);
    EXPECT_EQ(streams.out.str(), "End\n");

    std::cout << "direct" << std::endl;
    EXPECT_EQ(streams.out.str(), "End\ndirect\n");
}


TEST(bufferedLog, zeroIntervalLeavesCoutAlone)
{
    capturedStreams streams;
    std::streambuf* const before = std::cout.rdbuf();
    Foam::bufferedLog log(0);

    EXPECT_EQ(std::cout.rdbuf(), before);
    std::cout << "Time = 0.001" << std::endl;
    EXPECT_EQ(streams.out.str(), "Time = 0.001\n");
}
