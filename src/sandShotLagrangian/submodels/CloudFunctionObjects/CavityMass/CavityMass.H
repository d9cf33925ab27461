/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::CavityMass

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The sand mass inside named cavities of a pattern after every cloud
    step: moving, resting and retained (stopped at a vent) sand alike, by
    particle centre. A cavity is a box or a closed surface (an STL in
    constant/triSurface, e.g. the pattern's recess closed over its mouth,
    in the CAD's units with its scale). Writes one line a step to

        postProcessing/lagrangian/<cloud>/<name>/<startTime>/cavityMass.dat

    (time, the mass [kg] and fill fraction of each cavity, then each one's
    unfilled fraction) and prints the same on the log as a line starting
    with `cavityMass:`. The fill fraction is the sand's solid volume over
    the cavity's volume times packedSolidFraction, i.e. 1 for a cavity
    packed as the settled bed (the green sand's bulk density). The unfilled
    fraction is the part of the cavity's volume, over the air cells whose
    centres lie in it, whose own fill is below unfilledThreshold: a cavity
    with a part that stays empty at the end is "unfilled" (a `cavityFill:`
    line on the log at each write time says which), whatever its total
    mass.

Usage
    \verbatim
    cloudFunctions
    {
        cavities
        {
            type                cavityMass;
            packedSolidFraction 0.52;   // of a settled bed of the sand
            unfilledThreshold   0.5;    // a cell's fill below it: unfilled
            cavities
            {
                upperPocket { min (0.012 0.064 0.040); max (...); }
                pocketA     { surface "pocketA.stl"; scale 0.001; } // mm
            }
        }
    }
    \endverbatim

SourceFiles
    CavityMass.C

\*---------------------------------------------------------------------------*/

#ifndef CavityMass_H
#define CavityMass_H

#include "CloudFunctionObject.H"
#include "boundBox.H"
#include "OFstream.H"
#include "triSurfaceMesh.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class CavityMass
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- Cavity names, in the dictionary's order
        wordList names_;

        //- Cavity boxes [m]; a surface's bounding box
        List<boundBox> boxes_;

        //- Each surface cavity's closed surface (unset for a box)
        PtrList<triSurfaceMesh> surfaces_;

        //- Cavity volumes [m^3]
        scalarList volumes_;

        //- Solid fraction of the packed sand, for the fill fraction
        scalar packedSolidFraction_;

        //- A cell's fill below it counts as unfilled
        scalar unfilledThreshold_;

        //- The air cells whose centres lie in each cavity
        labelListList cavityCells_;

        //- The last step's unfilled fractions, for the write times' line
        scalarList lastUnfilled_;

        //- Output file (master only)
        autoPtr<OFstream> filePtr_;


    // Private Member Functions

        //- Read the cavities; FatalIOError on an empty or inverted box,
        //  a surface that is missing or not closed
        void readCavities();

        //- Does cavity i hold each of the points?
        boolList inside(const label i, const pointField& points) const;

        //- This processor's sand mass in each cavity [kg]
        scalarList localMasses() const;

        //- This processor's air-cell volume of each cavity and the part
        //  of it filled below the threshold [m^3]
        void localUnfilled(scalarList& volume, scalarList& unfilled) const;

        //- Open the file and write its header
        void openFile();


protected:

    //- At write times: which cavities are unfilled now, on the log (the
    //  file is written as it goes)
    virtual void write();


public:

    //- Runtime type information
    TypeName("cavityMass");


    // Constructors

        //- Construct from dictionary
        CavityMass
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        CavityMass(const CavityMass<CloudType>& cm);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new CavityMass<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~CavityMass() = default;


    // Member Functions

        //- Record the masses after the cloud has evolved
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "CavityMass.C"
#endif

#endif

// ************************************************************************* //
