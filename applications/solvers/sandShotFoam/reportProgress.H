// One progress line per step: simulated time, particles and sand mass
// (injected so far, in the domain, left the domain through open patches),
// and the estimated wall time left.
{
    const scalar massInDomain = returnReduce
    (
        sandCloud.massInSystem(),
        sumOp<scalar>()
    );
    scalar massInjected = 0;
    forAll(sandCloud.injectors(), i)
    {
        massInjected += sandCloud.injectors()[i].massInjected();
    }

    const scalar elapsed = runTime.elapsedClockTime();
    const scalar done =
        (runTime.value() - runTime.startTime().value())
       /max(runTime.endTime().value() - runTime.startTime().value(), VSMALL);

    Info<< "progress: t = " << runTime.timeName()
        << " s, particles = " << returnReduce(sandCloud.size(), sumOp<label>())
        << ", sand injected = " << massInjected
        << " kg, in domain = " << massInDomain
        << " kg, escaped = " << massInjected - massInDomain << " kg"
        << ", wall time left ~ "
        << (done > 0 ? max(elapsed*(1 - done)/done, 0) : 0) << " s" << endl;
}
