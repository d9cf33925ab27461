/*---------------------------------------------------------------------------*\
    sandShotFoam: green-sand DEM coupled to air for the DISAMATIC sand shot
    License: GPL-3.0-or-later (LICENSE), as OpenFOAM, from which it derives
-------------------------------------------------------------------------------
File
    validation/unit/contactCoefficientsTest.C

Description
    GoogleTest unit tests of the contact-law kernel (src/contactLaw): the
    coefficient ranges (each bad value a contactLaw::coefficientError
    naming its keyword), the effective moduli and the Rayleigh time,
    against hand computations.
    Every check states its tolerance and why (contactTestData.H: the
    reference grains and helpers).

\*---------------------------------------------------------------------------*/

#include "contactTestData.H"

using namespace contactLaw;
using namespace contactTest;


// * * * * * * * * * * * * * * * Coefficients  * * * * * * * * * * * * * * * //

// Round-off only: a few divisions of exact inputs
TEST(ContactParameters, EffectiveModuliOfEqualGrains)
{
    const contactParameters p = makeParameters(1);
    EXPECT_LE(relError(p.effectiveYoungsModulus, grainEstar), 1e-14);
    EXPECT_LE(relError(p.effectiveShearModulus, grainGstar), 1e-14);
}

TEST(CoefficientError, Restitution)
{
    EXPECT_EQ(coefficientError("restitution", 1), "");
    EXPECT_EQ(coefficientError("restitution", 0.5), "");
    for (double e : {0.0, 1.1, -0.1, std::nan("")})
    {
        SCOPED_TRACE(e);
        EXPECT_NE(coefficientError("restitution", e), "");
    }
}

TEST(CoefficientError, PoissonsRatio)
{
    EXPECT_EQ(coefficientError("poissonsRatio", 0.49), "");
    EXPECT_EQ(coefficientError("poissonsRatio", -0.99), "");
    EXPECT_NE(coefficientError("poissonsRatio", -1), "");
    EXPECT_NE(coefficientError("poissonsRatio", 0.5), "");
}

TEST(CoefficientError, YoungsModulus)
{
    EXPECT_EQ(coefficientError("youngsModulus", 5e6), "");
    EXPECT_NE(coefficientError("youngsModulus", 0), "");
    EXPECT_NE(coefficientError("youngsModulus", -5e6), "");
    EXPECT_NE
    (
        coefficientError
        (
            "youngsModulus",
            std::numeric_limits<double>::infinity()
        ),
        ""
    );
}

TEST(CoefficientError, NonNegativeCoefficients)
{
    for (const char* key :
        {"staticFriction", "rollingResistance", "cohesionEnergy"})
    {
        SCOPED_TRACE(key);
        EXPECT_EQ(coefficientError(key, 0), "");
        EXPECT_EQ(coefficientError(key, 0.3), "");
        EXPECT_NE(coefficientError(key, -1e-9), "");
    }
}

TEST(CoefficientError, UnknownKeyword)
{
    const std::string msg = coefficientError("frictionCoefficient", 0.3);
    EXPECT_NE(msg, "");
    EXPECT_NE(msg.find("frictionCoefficient"), std::string::npos) << msg;
}



// * * * * * * * * * * * * * * * * Rayleigh time  * * * * * * * * * * * * * * //

// By hand: G = 5e6/2.6 Pa, sqrt(rho/G) = sqrt(1.3e-3) s/m,
// t_R = pi 1e-3 sqrt(1.3e-3)/(0.1631 0.3 + 0.8766) = 1.22385804880868e-4 s.
// 1e-12: the literal carries 15 digits
TEST(RayleighTime, HandComputation)
{
    EXPECT_LE
    (
        relError
        (
            rayleighTime(grainR, grainRho, grainE, grainNu),
            1.22385804880868e-4
        ),
        1e-12
    );
}


// ************************************************************************* //


// ************************************************************************* //
