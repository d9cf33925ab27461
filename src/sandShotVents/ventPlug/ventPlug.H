/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    Foam::ventPlug

Description
    One vent plug of a vent group (constant/ventSettings): a round insert
    of the group's kind set into a wall, anywhere and of any size against
    the air's cells. Its disc, in the plane of each wall face whose plane
    passes near its centre, covers part of that face (discPolygonArea.H):
    the face then passes air through that part only, with the group's
    resistance at the plug's own speed (ventSettings).

    \verbatim
    plugs
    {
        lowerPocket1 { centre (0.052 0.030 0.048); diameter 0.008; }
    }
    \endverbatim
    centre [m] on the wall, diameter [m] of the insert's open face. A
    face takes the plug when its plane passes within half the face's size
    (the square root of its area) of the centre, so that a plug on a
    snapped, faceted wall finds the facets under it.

SourceFiles
    ventPlug.C

\*---------------------------------------------------------------------------*/

#ifndef ventPlug_H
#define ventPlug_H

#include "dictionary.H"
#include "face.H"
#include "pointField.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class ventPlug Declaration
\*---------------------------------------------------------------------------*/

class ventPlug
{
    // Private data

        word name_;

        point centre_;

        scalar diameter_;


public:

    // Constructors

        //- Construct null (for lists)
        ventPlug();

        //- Read centre and diameter from dict; FatalIOError naming the
        //  file and entry on a missing or non-positive diameter
        ventPlug(const word& name, const dictionary& dict);


    // Member Functions

        const word& name() const
        {
            return name_;
        }

        const point& centre() const
        {
            return centre_;
        }

        scalar diameter() const
        {
            return diameter_;
        }

        //- The plug's open face area [m^2]
        scalar area() const;

        //- The area [m^2] of face f that the plug covers: 0 unless the
        //  face's plane passes within half the face's size of the centre
        scalar coveredArea(const face& f, const pointField& points) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
