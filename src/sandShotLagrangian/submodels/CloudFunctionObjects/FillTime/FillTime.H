/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::FillTime

Group
    grpLagrangianIntermediateFunctionObjects

Description
    Where and when the sand fills the mould, as fields a foundry engineer
    opens in ParaView with the air's: after every cloud step the sand's
    bulk density in each air cell (its particles' mass, by centre, over
    the cell volume) and, from it, the time each cell first reached
    fillThreshold of the green sand's settled bulk density. Written at the
    write times:
    - sandBulkDensity [kg/m^3];
    - fillFraction: sandBulkDensity/bulkDensity (1: packed as the settled
      bed of the fill test);
    - fillTime [s]: when the cell first reached fillThreshold; -1 where it
      has not (yet). Read back on a restart, so it carries on.

Usage
    \verbatim
    cloudFunctions
    {
        fill
        {
            type            fillTime;
            bulkDensity     900;    // kg/m^3, the settled green sand's
            fillThreshold   0.5;    // of bulkDensity: the cell is filled
        }
    }
    \endverbatim

SourceFiles
    FillTime.C

\*---------------------------------------------------------------------------*/

#ifndef FillTime_H
#define FillTime_H

#include "CloudFunctionObject.H"
#include "volFields.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

template<class CloudType>
class FillTime
:
    public CloudFunctionObject<CloudType>
{
    // Private data

        //- The settled green sand's bulk density [kg/m^3]
        scalar bulkDensity_;

        //- Fraction of bulkDensity at which a cell counts as filled
        scalar fillThreshold_;

        //- The fields (registered for writing; a copy has none)
        autoPtr<volScalarField> sandBulkDensity_;
        autoPtr<volScalarField> fillFraction_;
        autoPtr<volScalarField> fillTime_;


    // Private Member Functions

        //- Positive entry of the coefficients; FatalIOError otherwise
        scalar readPositive(const word& key) const;

        //- Create the fields at the start time (fillTime read back if
        //  the start time has it)
        void createFields();


protected:

    //- Nothing extra at write times: the fields write themselves
    virtual void write();


public:

    //- Runtime type information
    TypeName("fillTime");


    // Constructors

        //- Construct from dictionary
        FillTime
        (
            const dictionary& dict,
            CloudType& owner,
            const word& modelName
        );

        //- Construct copy (the fields are not copied: a copy makes none)
        FillTime(const FillTime<CloudType>& ft);

        //- Construct and return a clone
        virtual autoPtr<CloudFunctionObject<CloudType>> clone() const
        {
            return autoPtr<CloudFunctionObject<CloudType>>
            (
                new FillTime<CloudType>(*this)
            );
        }


    //- Destructor
    virtual ~FillTime() = default;


    // Member Functions

        //- The sand's bulk density and the cells' fill times after the
        //  cloud has evolved
        virtual void postEvolve();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "FillTime.C"
#endif

#endif

// ************************************************************************* //
