# sandShotFoam discrepancy workflow checks (hiddenEffects.py): the workflow
# (sandDiscrepancy) on synthetic measurements in which an effect is hidden,
# a coefficient mis-calibrated, nothing hidden (negative control), a change
# outside the effects library (a slower slump lift), the
# chamber's vent settings DEM-only against coupled data, the vent inserts'
# resistance and clogging hidden in the coupled shot's pressure and pocket
# fill against time; and its bad-input errors. The unit tests of its numerics are unit.chiSquare.*,
# unit.levenbergMarquardt.*, unit.explainResidual.*, unit.covariance.*.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# Each runs its cases two at a time: it takes both cores. The calibration
# tests share one run store (the present model's runs are made once), so
# they run one after another in this order.
set(previous "")
foreach(check badInput negativeControl rollingResistance cohesion
        miscalibration outsideLibrary rollingWall airCoupling ventResistance
        ventClogging)
    add_test(NAME discrepancy.${check}
        COMMAND ${Python3_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/discrepancy/hiddenEffects.py ${check})
    set_tests_properties(discrepancy.${check} PROPERTIES
        LABELS discrepancy TIMEOUT 2400 COST 200 PROCESSORS 2)
    if(previous)
        set_tests_properties(discrepancy.${check} PROPERTIES
            DEPENDS discrepancy.${previous})
    endif()
    set(previous ${check})
endforeach()
