/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
\*---------------------------------------------------------------------------*/

#include "ventPlug.H"
#include "discPolygonArea.H"
#include "mathematicalConstants.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::ventPlug::ventPlug()
:
    name_(),
    centre_(Zero),
    diameter_(0)
{}


Foam::ventPlug::ventPlug(const word& name, const dictionary& dict)
:
    name_(name),
    centre_(dict.get<point>("centre")),
    diameter_(dict.get<scalar>("diameter"))
{
    if (diameter_ <= 0)
    {
        FatalIOErrorInFunction(dict)
            << "Vent plug " << name_ << ": diameter " << diameter_
            << " must be positive in " << dict.name() << nl
            << exit(FatalIOError);
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::ventPlug::area() const
{
    return 0.25*constant::mathematical::pi*sqr(diameter_);
}


Foam::scalar Foam::ventPlug::coveredArea
(
    const face& f,
    const pointField& points
) const
{
    const vector areaNormal(f.areaNormal(points));
    const scalar faceArea = mag(areaNormal);
    if (faceArea <= 0)
    {
        return 0;
    }
    const vector n(areaNormal/faceArea);
    const point origin(f.centre(points));
    const scalar height = (centre_ - origin) & n;
    if (mag(height) > 0.5*Foam::sqrt(faceArea))
    {
        return 0;
    }

    // The face and the plug's centre in the face's plane
    vector e1(points[f[0]] - origin);
    e1 -= (e1 & n)*n;
    e1 /= mag(e1);
    const vector e2(n ^ e1);

    std::vector<ventGeometry::point2> polygon(f.size());
    forAll(f, i)
    {
        const vector d(points[f[i]] - origin);
        polygon[i] = {d & e1, d & e2};
    }
    const vector c(centre_ - origin);

    return ventGeometry::discPolygonArea
    (
        {c & e1, c & e2},
        0.5*diameter_,
        polygon
    );
}


// ************************************************************************* //
