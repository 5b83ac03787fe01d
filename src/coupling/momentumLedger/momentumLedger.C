/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
\*---------------------------------------------------------------------------*/

#include "momentumLedger.H"
#include "zeroGradientFvPatchFields.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::momentumLedger::momentumLedger
(
    const fvMesh& mesh,
    const scalar rhoFluid
)
:
    mesh_(mesh),
    rho_(rhoFluid),
    ledger_
    (
        IOobject
        (
            "momentumLedger",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimAcceleration, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    accelLedger_
    (
        IOobject
        (
            "accelLedger",
            mesh.time().timeName(),
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        ),
        mesh,
        dimensionedVector("zero", dimAcceleration, Zero),
        zeroGradientFvPatchVectorField::typeName
    ),
    accelPrepaid_(mesh.nCells(), Zero),
    state_
    (
        IOobject
        (
            "couplingState",
            mesh.time().timeName(),
            "uniform",
            mesh,
            IOobject::READ_IF_PRESENT,
            IOobject::AUTO_WRITE
        )
    ),
    particleImpulse_(state_.lookupOrDefault<vector>("particleImpulse", Zero)),
    fluidImpulse_(state_.lookupOrDefault<vector>("fluidImpulse", Zero)),
    owed_(Zero),
    intervalImpulse_(Zero),
    impulseScale_(state_.lookupOrDefault<scalar>("impulseScale", 0)),
    implicitImpulse_
    (
        state_.lookupOrDefault<vector>("implicitImpulse", Zero)
    ),
    accelImpulse_(state_.lookupOrDefault<vector>("accelImpulse", Zero)),
    lastStepResidual_(0),
    stepSource_(Zero),
    stepImplicitSource_(Zero)
{
    // What the ledger owes at the start (restart): as the last run left it
    // (couplingState, unrounded); without it, from the ledger field
    owed_ =
        state_.found("owed")
      ? state_.get<vector>("owed")
      : rho_*mesh.time().deltaTValue()
       *gSum(mesh.V().field()*ledger_.primitiveField());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::momentumLedger::stepInIntervalAtStart() const
{
    return state_.lookupOrDefault<label>("stepInInterval", 0);
}


void Foam::momentumLedger::addInterval
(
    const vector& totalImpulse,
    const scalar sumMag
)
{
    intervalImpulse_ = totalImpulse;
    particleImpulse_ += intervalImpulse_;
    impulseScale_ += sumMag;
}


void Foam::momentumLedger::correct
(
    const vectorField& Fp,
    const scalarField& K,
    const scalarField& KA,
    const vectorField& Un,
    const vectorField& U0,
    const label stepInInterval,
    const label couplingInterval
)
{
    const scalar deltaT = mesh_.time().deltaTValue();
    const scalarField& V = mesh_.V().field();
    const scalar rho = rho_;

    // What the fluid received in this step, as it stands in its equation
    const vectorField received
    (
        -Fp/rho + K*(U0 - Un) + ledger_.primitiveField()
    );
    const vector stepFluid = rho*deltaT*gSum(V*received);
    stepSource_ = stepFluid/deltaT;
    stepImplicitSource_ =
        rho*gSum(V*(K*(U0 - Un) + ledger_.primitiveField()));
    fluidImpulse_ += stepFluid;
    // The implicit parts, drag and fluid acceleration, separately
    implicitImpulse_ += rho*deltaT*gSum(V*(K - KA)*(U0 - Un));
    accelImpulse_ += rho*deltaT*gSum(V*KA*(U0 - Un));

    // The implicit parts' difference, paid back: the drag part in the next
    // step; the fluid-acceleration part, summed over the interval, in equal
    // parts over the next interval's steps, where it cancels the particles'
    // reaction -c_i DUf/Dt (held over that interval) step by step. Paying it
    // back in the next step only (right for couplingInterval 1) leaves the
    // held reaction explicit in the interval's later steps: a feedback of
    // gain r + r^2 + ... + r^(N-1), r = beta/(alpha + beta) ~ 0.65 in a
    // packed bed, unstable from N = 3 (measured: N = 4 diverging, 8 diverged)
    accelPrepaid_ += KA*(Un - U0);
    if (stepInInterval == 0)
    {
        accelLedger_.primitiveFieldRef() = accelPrepaid_/couplingInterval;
        accelLedger_.correctBoundaryConditions();
        accelPrepaid_ = Zero;
    }
    ledger_.primitiveFieldRef() =
        (K - KA)*(Un - U0) + accelLedger_.primitiveField();
    ledger_.correctBoundaryConditions();
    {
        // Still to pay: the next step's ledger, the rest of this interval's
        // fluid-acceleration instalments, what this interval has taken
        const label left =
            stepInInterval == 0
          ? couplingInterval - 1
          : couplingInterval - stepInInterval - 1;
        owed_ =
            rho*deltaT
           *gSum
            (
                V
               *(
                    ledger_.primitiveField()
                  + scalar(left)*accelLedger_.primitiveField()
                  + accelPrepaid_
                )
            );
    }

    lastStepResidual_ = residual(stepInInterval, couplingInterval);

    {
        // A dictionary entry keeps its value as text, made at the default
        // precision: at 17 digits a restart reads back the unrounded sums
        const unsigned int userPrecision = IOstream::defaultPrecision(17);
        state_.set("particleImpulse", particleImpulse_);
        state_.set("fluidImpulse", fluidImpulse_);
        state_.set("owed", owed_);
        state_.set("impulseScale", impulseScale_);
        state_.set("implicitImpulse", implicitImpulse_);
        state_.set("accelImpulse", accelImpulse_);
        state_.set("stepInInterval", stepInInterval);
        IOstream::defaultPrecision(userPrecision);
    }

    if (mesh_.time().writeTime() && stepInInterval != 0)
    {
        WarningInFunction
            << "Writing time " << mesh_.time().timeName() << " inside a "
            << "coupling interval (" << stepInInterval << " of "
            << couplingInterval << " steps): it cannot be restarted from. "
            << "Make the write interval a multiple of couplingInterval."
            << endl;
    }
}


Foam::scalar Foam::momentumLedger::residual
(
    const label stepInInterval,
    const label couplingInterval
) const
{
    // Part of the last interval's impulse the fluid has yet to receive
    const scalar pendingFraction =
        stepInInterval == 0
      ? 0
      : scalar(couplingInterval - stepInInterval)/couplingInterval;

    const vector r =
        particleImpulse_ + fluidImpulse_ + owed_
      - pendingFraction*intervalImpulse_;

    return mag(r)/max(impulseScale_, VSMALL);
}


Foam::scalar Foam::momentumLedger::owedFraction() const
{
    return mag(owed_)/max(impulseScale_, VSMALL);
}


Foam::scalar Foam::momentumLedger::implicitFraction() const
{
    const scalar magP = mag(particleImpulse_);
    return magP > VSMALL ? (implicitImpulse_ & particleImpulse_)/sqr(magP) : 0;
}


void Foam::momentumLedger::writeSummary
(
    const bool implicitFluidAcceleration
) const
{
    Info<< "    momentum exchange: particles received " << particleImpulse_
        << " N s, fluid " << fluidImpulse_ << " N s, owed " << owed_
        << " N s; residual " << lastStepResidual_
        << " of the exchanged impulse" << nl
        << "    implicit drag part of the fluid's source: "
        << implicitImpulse_ << " N s, " << 100*implicitFraction()
        << " % of the particles' impulse (what the fluid would miss "
        << "without the ledger)" << nl
        << "    implicit fluid-acceleration part of the fluid's source: "
        << accelImpulse_ << " N s ("
        << (implicitFluidAcceleration ? "implicitFluidAcceleration true"
            : "off") << "; paid back by the ledger)" << nl;
}


// ************************************************************************* //
