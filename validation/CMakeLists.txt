# sandShotFoam validation: unit tests of the header-only contact-law kernel
# (src/contactLaw), the discrepancy fit, the vent plugs' geometry and the
# solver's log holder, built with CMake and run with ctest, independently of
# OpenFOAM and wmake.
#
#   cmake -S validation -B /tmp/unitbuild
#   cmake --build /tmp/unitbuild -j2
#   (cd /tmp/unitbuild && ctest --output-on-failure)

cmake_minimum_required(VERSION 3.16)
project(sandShotFoamTests CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(GTest REQUIRED)
include(GoogleTest)
enable_testing()

# GTest::gtest_main from CMake >= 3.20 / GTest's own config; GTest::Main before
if(TARGET GTest::gtest_main)
    set(gtestMain GTest::gtest_main)
else()
    set(gtestMain GTest::Main)
endif()

# The kernel: one include folder per part. lnInclude is skipped: it is the
# symlink farm wmake generates (git-ignored) and may be absent or stale.
file(GLOB contactLawEntries LIST_DIRECTORIES true
    "${CMAKE_CURRENT_SOURCE_DIR}/../src/contactLaw/*")
foreach(entry IN LISTS contactLawEntries)
    get_filename_component(entryName "${entry}" NAME)
    if(IS_DIRECTORY "${entry}" AND NOT entryName STREQUAL "lnInclude")
        include_directories("${entry}")
    endif()
endforeach()


# Unit tests
# ~~~~~~~~~~

# One test file per part of the kernel, one executable
set(contactTests
    unit/contactCoefficientsTest.C
    unit/restitutionDampingTest.C
    unit/hertzNormalTest.C
    unit/cohesionTest.C
    unit/mindlinTangentialTest.C
    unit/constantTorqueRollingTest.C
    unit/elasticPlasticRollingTest.C
    unit/greenSandContactTest.C
    unit/frictionLoadTest.C
    unit/impactTest.C
    unit/contactBatchTest.C)
add_executable(greenSandContactTest ${contactTests})
# .C is OpenFOAM's C++ extension; say so rather than rely on the default list
set_source_files_properties(${contactTests} PROPERTIES LANGUAGE CXX)
target_compile_options(greenSandContactTest PRIVATE -Wall -Wextra -fno-math-errno)
target_link_libraries(greenSandContactTest PRIVATE ${gtestMain})

# One ctest test per TEST, named unit.<Suite>.<Name>
gtest_discover_tests(greenSandContactTest TEST_PREFIX "unit."
    PROPERTIES LABELS unit)

# A unit test of pure C++ beside the kernel: NAME, its include folder and
# its sources (.C)
function(add_unit_test name include)
    add_executable(${name} ${ARGN})
    set_source_files_properties(${ARGN} PROPERTIES LANGUAGE CXX)
    target_include_directories(${name} PRIVATE "${include}")
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    target_link_libraries(${name} PRIVATE ${gtestMain})
    gtest_discover_tests(${name} TEST_PREFIX "unit."
        PROPERTIES LABELS unit)
endfunction()

# The vent plugs' geometry (src/sandShotVents/ventPlug)
add_unit_test(ventPlugAreaTest
    "${CMAKE_CURRENT_SOURCE_DIR}/../src/sandShotVents/ventPlug"
    unit/ventPlugAreaTest.C)

# The solver's log holder (applications/solvers/sandShotFoam/bufferedLog)
add_unit_test(bufferedLogTest
    "${CMAKE_CURRENT_SOURCE_DIR}/../applications/solvers/sandShotFoam/bufferedLog"
    unit/bufferedLogTest.C
    ../applications/solvers/sandShotFoam/bufferedLog/bufferedLog.C)

# The discrepancy workflow's numerics (src/discrepancyFit, Eigen)
find_package(Eigen3 REQUIRED NO_MODULE)
add_unit_test(discrepancyFitTest
    "${CMAKE_CURRENT_SOURCE_DIR}/../src/discrepancyFit/leastSquares"
    unit/discrepancyFitTest.C)
target_link_libraries(discrepancyFitTest PRIVATE Eigen3::Eigen)


# Verification cases
# ~~~~~~~~~~~~~~~~~~
# Scripted verification cases (validation/verification/tests.cmake)

include(${CMAKE_CURRENT_SOURCE_DIR}/verification/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/calibration/tests.cmake OPTIONAL)
include(${CMAKE_CURRENT_SOURCE_DIR}/discrepancy/tests.cmake OPTIONAL)
