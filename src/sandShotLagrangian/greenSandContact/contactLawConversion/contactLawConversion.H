/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Description
    Conversions between OpenFOAM's vector and the contact-law kernel's vec3,
    and the kernel's view of a colliding parcel.

\*---------------------------------------------------------------------------*/

#ifndef contactLawConversion_H
#define contactLawConversion_H

#include "vector.H"
#include "contactGeometry.H"

namespace Foam
{

inline contactLaw::vec3 toContact(const vector& v)
{
    return contactLaw::vec3(v.x(), v.y(), v.z());
}

inline vector toFoam(const contactLaw::vec3& v)
{
    return vector(v.x, v.y, v.z);
}

//- The kernel's body for a colliding parcel (one particle per parcel)
template<class ParcelType>
inline contactLaw::body contactBody(const ParcelType& p)
{
    contactLaw::body b;
    b.position = toContact(p.position());
    b.velocity = toContact(p.U());
    b.omega = toContact(p.omega());
    b.radius = 0.5*p.d();
    b.mass = p.mass();
    return b;
}

} // End namespace Foam

#endif
