/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
Class
    contactLaw::vec3

Description
    The 3-vector of the pure contact-law kernel. The kernel is kept free of
    OpenFOAM (and of the mesh) so that it is unit-testable on its own and
    callable from any collision engine on plain arrays; the OpenFOAM
    sub-models convert Foam::vector to and from it.

\*---------------------------------------------------------------------------*/

#ifndef contactLaw_contactVector_H
#define contactLaw_contactVector_H

#include <cmath>

namespace contactLaw
{

struct vec3
{
    double x = 0, y = 0, z = 0;

    constexpr vec3() = default;
    constexpr vec3(double a, double b, double c) : x(a), y(b), z(c) {}

    vec3& operator+=(const vec3& b) { x += b.x; y += b.y; z += b.z; return *this; }
    vec3& operator-=(const vec3& b) { x -= b.x; y -= b.y; z -= b.z; return *this; }
    vec3& operator*=(double s) { x *= s; y *= s; z *= s; return *this; }
};

inline vec3 operator+(const vec3& a, const vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline vec3 operator-(const vec3& a, const vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline vec3 operator-(const vec3& a) { return {-a.x, -a.y, -a.z}; }
inline vec3 operator*(double s, const vec3& a) { return {s*a.x, s*a.y, s*a.z}; }
inline vec3 operator*(const vec3& a, double s) { return s*a; }
inline double dot(const vec3& a, const vec3& b) { return a.x*b.x + a.y*b.y + a.z*b.z; }
inline vec3 cross(const vec3& a, const vec3& b)
{
    return {a.y*b.z - a.z*b.y, a.z*b.x - a.x*b.z, a.x*b.y - a.y*b.x};
}
inline double mag(const vec3& a) { return std::sqrt(dot(a, a)); }
inline bool isZero(const vec3& a) { return a.x == 0 && a.y == 0 && a.z == 0; }

} // End namespace contactLaw

#endif
