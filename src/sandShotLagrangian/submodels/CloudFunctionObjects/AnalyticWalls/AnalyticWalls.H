/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::AnalyticWalls

Group
    grpLagrangianIntermediateFunctionObjects

Description
    The moving walls of a tester, given by formula (Foam::testerWall:
    planes and cylinders that translate, turn or are load-controlled), that
    greenSandWall touches beside the mesh walls: the ring shear tester's
    ring and lid, the slump test's mould. This function object owns them:
    once a fluid step it sums their loads over processors, averages them
    over the step's collision sub-steps, moves the servo walls, keeps their
    state for restarts (uniform/lagrangian/<cloud>/<cloud>OutputProperties)
    and every interval steps writes a line a wall to
        postProcessing/lagrangian/<cloud>/<name>/<startTime>/<wall>.dat
    (time, displacement along the normal/axis, force of the sand on the
    wall, normal load, the servo's target load, torque about the wall's
    axis, contacts; means over the interval).

    The walls need the greenSandWall wall model (it evaluates the contacts).

Usage
    \verbatim
    cloudFunctions
    {
        tester
        {
            type        analyticWalls;
            interval    10;             // optional: steps between lines
            walls
            {
                lid
                {
                    shape   plane;
                    origin  (0 0 0.03);
                    normal  (0 0 -1);   // into the sand
                    servo   { load constant 5; maxSpeed 0.05; }
                    particleWall { staticFriction 10; }  // optional
                }
                mould
                {
                    shape   cylinder;
                    origin  (0 0 0);
                    axis    (0 0 1);
                    radius  0.025;
                    length  0.05;
                    sand    inside;
                    translation { velocity (0 0 0.05); start 0.5; }
                }
            }
        }
    }
    \endverbatim

SourceFiles
    AnalyticWalls.C

\*---------------------------------------------------------------------------*/

#ifndef AnalyticWalls_H
#define AnalyticWalls_H

#include "CloudFunctionObject.H"
#include "testerWall.H"
#include "OFstream.H"
#include "PtrList.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class AnalyticWalls
:
    public CloudFunctionObject<CloudType>
{
public:

    //- A wall's loads, mean over a step's sub-steps, summed over processors
    struct wallLoads
    {
        vector force = Zero;        // of the sand on the wall [N]
        scalar load = 0;            // normal load [N]
        scalar torque = 0;          // about the wall's axis [N m]
        label contacts = 0;
    };


private:

    // Private data

        PtrList<testerWall> walls_;

        //- Steps between lines
        label interval_;

        //- Steps since the last line
        label stepsSinceLine_;

        //- Collision sub-steps seen this step, and the time of the last
        label subSteps_;
        scalar lastSubStepTime_;

        //- The last step's loads, and their sums since the last line
        List<wallLoads> stepLoads_;
        List<wallLoads> lineSums_;

        //- One file a wall (master only)
        PtrList<OFstream> files_;


    // Private Member Functions

        void readWalls();

        void openFiles();


protected:

    //- Nothing to write at write times: the walls' state is kept in the cloud's output properties
    virtual void write()
    {}


public:

    //- Runtime type information
    TypeName("analyticWalls");


    // Constructors

        //- Construct from dictionary
        AnalyticWalls
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy
        AnalyticWalls(const AnalyticWalls<CloudType>& aw);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new AnalyticWalls<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~AnalyticWalls() = default;


    // Member Functions

        //- The walls, for greenSandWall
        PtrList<testerWall>& walls() { return walls_; }

        //- greenSandWall calls this at each contact evaluation: counts the
        //  sub-steps of the step
        void noteSubStep(const scalar t)
        {
            if (t != lastSubStepTime_)
            {
                lastSubStepTime_ = t;
                ++subSteps_;
            }
        }

        //- Index of a wall by name; FatalIOError when there is none
        label wallIndex(const word& name, const dictionary& asker) const;

        //- The last step's loads of wall i
        const wallLoads& stepLoads(const label i) const
        {
            return stepLoads_[i];
        }

        //- Average the step's loads, move the servo walls, write
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "AnalyticWalls.C"
#endif

#endif

// ************************************************************************* //
