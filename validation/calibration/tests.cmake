# sandShotFoam calibration checks: each script pours (or shears, or slumps)
# a case of run/calibration/ at its test size and checks what physics
# demands of it (see the script's docstring). The cross-code check against
# LIGGGHTS (sandPileCrossCode.py) is a validation script, not a test: its
# last result is in run/calibration/README.md.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Each runs its cases two at a time: it takes both cores
foreach(check bulkDensity sandPileDirections ringShearDirections
        ringShearCohesion slumpDirections)
    add_test(NAME calibration.${check}
        COMMAND ${Python3_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/calibration/${check}.py)
    set_tests_properties(calibration.${check} PROPERTIES
        LABELS calibration TIMEOUT 2400 COST 150 PROCESSORS 2)
endforeach()
