/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::contactOverlap

Description
    The contacts' overlap over radius, delta/R_min (R_min the smaller
    radius of a pair, the particle's at a wall), gathered from every contact
    the law evaluates (greenSandPair, greenSandWall and the fast engine that
    calls them) and read once a fluid step by the solver's report: the
    largest and the mean over the step's contacts and collision sub-steps.

    Hertz's law is a small-strain result: DEM practice keeps the largest
    overlap at a few per cent of the radius, and a softened modulus is
    acceptable where the bulk result is shown insensitive to it (Lommen et
    al. 2014; Paulick et al. 2015). The first step whose largest overlap
    exceeds the warning ratio (overlapWarning in greenSandPairCoeffs,
    default 0.05) is warned about, naming the ratio, the step and the
    dictionary, and the run's largest is kept for the report.

    One object per cloud, held in the cloud's registry, so that the pair
    and wall models of either engine add to the same one.

    References:
    \verbatim
        Lommen, S., Schott, D., Lodewijks, G. (2014).
        DEM speedup: stiffness effects on behavior of bulk material.
        Particuology, 12, 107-112.

        Paulick, M., Morgeneyer, M., Kwade, A. (2015).
        Review on the influence of elastic particle properties on DEM
        simulation results. Powder Technology, 283, 66-76.
    \endverbatim

SourceFiles
    contactOverlap.C

\*---------------------------------------------------------------------------*/

#ifndef contactOverlap_H
#define contactOverlap_H

#include "regIOobject.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                       Class contactOverlap Declaration
\*---------------------------------------------------------------------------*/

class contactOverlap
:
    public regIOobject
{
public:

    //- One fluid step's overlaps, over all processors
    struct sample
    {
        scalar max;
        scalar mean;
        label contacts;
    };


private:

    // Private data

        //- This processor's sums since the last take()
        scalar max_;
        scalar sum_;
        label count_;

        //- The ratio warned about, and the dictionary that gave it
        scalar warningRatio_;
        string warningSource_;

        //- The run's largest overlap ratio and whether it was warned about
        scalar runMax_;
        bool warned_;


public:

    //- Runtime type information
    TypeName("contactOverlap");


    // Constructors

        //- Construct in the given cloud's registry
        explicit contactOverlap(const objectRegistry& cloud);


    // Selectors

        //- The cloud's monitor, made on first use
        static contactOverlap& New(const objectRegistry& cloud);


    // Member Functions

        //- Count one contact's overlap over radius
        inline void add(const scalar ratio)
        {
            max_ = (ratio > max_ ? ratio : max_);
            sum_ += ratio;
            ++count_;
        }

        //- Set the warning ratio from the given dictionary's keyword
        //  overlapWarning (default 0.05), checked in (0, 1)
        void readWarningRatio(const dictionary& dict);

        scalar warningRatio() const
        {
            return warningRatio_;
        }

        //- The step's sample over all processors, reset for the next;
        //  warns the first time the largest exceeds the warning ratio
        sample take();

        //- The run's largest overlap ratio so far
        scalar runMax() const
        {
            return runMax_;
        }

        //- Nothing to write
        virtual bool writeData(Ostream&) const
        {
            return true;
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
