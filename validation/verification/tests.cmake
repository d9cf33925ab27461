# sandShotFoam verification cases: each script clones a case of
# run/verification/, runs sandShotFoam on it and compares with analytic
# references (see the script's docstring). They need the OpenFOAM
# environment of etc/bashrc, which validation/Alltest sources.

find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The long checks (settlingBed, fluidisedBed, coupledShot) run on the fast
# engine only, below: on pairCollision they take 550 s, 1100-1500 s and
# 230 s of the suite's two cores, and add nothing the suite lacks.
# engines.py runs the settling bed on both engines side by side through
# its contact phase and requires the same masses and energies; the
# air-sand coupling (drag, void fraction, momentum source, vents) lives in
# the cloud, not in the collision engine. Run by hand, e.g.
#   python3 validation/verification/fluidisedBed.py
foreach(check normalImpact obliqueImpact rolling cohesion
        badInput restart parallel terminalSpeed ventFlow packedBed
        ventBadInput disamaticVents engines ventWall cavityMass
        patternShot patternLibrary slotPlug)
    add_test(NAME verification.${check}
        COMMAND ${Python3_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/verification/${check}.py)
    set_tests_properties(verification.${check} PROPERTIES
        LABELS verification TIMEOUT 2400)
endforeach()

# The checks with particle contacts once more on the fast collision engine
# (greenSandFast selected in each cloud by verification.py): both engines
# must pass the same references
foreach(check normalImpact obliqueImpact rolling cohesion settlingBed
        badInput restart parallel coupledShot fluidisedBed slotPlug
        rebalance)
    add_test(NAME verification.greenSandFast.${check}
        COMMAND ${Python3_EXECUTABLE}
            ${CMAKE_CURRENT_SOURCE_DIR}/verification/${check}.py)
    set_tests_properties(verification.greenSandFast.${check} PROPERTIES
        LABELS "verification;greenSandFast" TIMEOUT 2400
        ENVIRONMENT SANDSHOT_COLLISION_MODEL=greenSandFast)
endforeach()
set_tests_properties(verification.greenSandFast.parallel
    verification.greenSandFast.coupledShot
    verification.greenSandFast.rebalance PROPERTIES PROCESSORS 2)

# The long checks first, so that ctest -j2 runs them side by side
# disamaticVents: 12 shots of the default chamber and 2 at the test size,
# two to four at a time: it takes both cores, so that ctest runs nothing
# beside it
set_tests_properties(verification.disamaticVents PROPERTIES COST 1200
    TIMEOUT 3600 PROCESSORS 2)
set_tests_properties(verification.parallel PROPERTIES PROCESSORS 2)
# patternLibrary: seven shots of the library's jobs, two at a time
set_tests_properties(verification.patternLibrary PROPERTIES COST 300
    PROCESSORS 2)
set_tests_properties(verification.parallel PROPERTIES COST 50)
