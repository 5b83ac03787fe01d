/*---------------------------------------------------------------------------*\
  ccdmFoam: CFD-DEM for liquid-particle flows, on OpenFOAM v1912
-------------------------------------------------------------------------------
Class
    Foam::momentumLedger

Description
    The exchange's momentum bookkeeping: what the particles received, what
    the fluid received as its equation stands, what is still owed to it,
    and the restart state that makes a restart continue the balance.

    Fluid momentum source (kinematic, model B, doc/formulation.md):
        S = -Fp/rho_f - K (U^{n+1} - U^n) + L^n
    with fvm::Sp(K, U) in the matrix (semi-implicit) and the explicit rest.
    The implicit part changes what the fluid receives by K (U^n - U^{n+1});
    the ledger L^{n+1} = K (U^{n+1} - U^n) pays that back explicitly in the
    next step, so the cumulative exchange balances to round-off
    (residual()). The fluid-acceleration part of K (KAccel, c_i/dt) is paid
    back over the next coupling interval's steps in equal instalments
    (accelLedger), where it cancels the particles' held reaction -c_i DUf/Dt
    step by step (doc/solver.md, section 3).

    This balance is built from the exchange's own impulses: the
    independent check of what the fluid's equations receive is
    momentumAudit.

    Files: <time>/momentumLedger, <time>/accelLedger (fields) and
    <time>/uniform/couplingState (impulses, the step in the interval).

SourceFiles
    momentumLedger.C

\*---------------------------------------------------------------------------*/

#ifndef momentumLedger_H
#define momentumLedger_H

#include "volFields.H"
#include "exactIOdictionary.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{

class momentumLedger
{
    // Private data

        const fvMesh& mesh_;

        //- Fluid density [kg/m3]
        const scalar rho_;

        //- Momentum owed to the fluid (kinematic force density) [m/s2]:
        //  paid in the next step (drag part + accelLedger_)
        volVectorField ledger_;

        //- The fluid-acceleration part of the ledger [m/s2]: what the
        //  implicit fluid acceleration took over the previous coupling
        //  interval, paid back in equal parts over each step of the current
        //  one
        volVectorField accelLedger_;

        //- The implicit fluid-acceleration part taken so far in the current
        //  interval, sum_k KAccel (U^{k+1} - U^k) [m/s2]
        vectorField accelPrepaid_;

        //- Restart and balance bookkeeping, <time>/uniform/couplingState
        exactIOdictionary state_;


    // Momentum balance [N s]

        vector particleImpulse_;
        vector fluidImpulse_;
        vector owed_;
        vector intervalImpulse_;
        scalar impulseScale_;

        //- Cumulative implicit-drag part K (U^n - U^{n+1}) of what the fluid
        //  received: what a scheme without the ledger (DPMFoam's) would
        //  lose or gain [N s]
        vector implicitImpulse_;

        //- Cumulative implicit fluid-acceleration part KAccel (U^n -
        //  U^{n+1}) of what the fluid received [N s]
        vector accelImpulse_;

        scalar lastStepResidual_;

        //- The fluid's source of the last step [N]: in all, and the part
        //  from the implicit terms and the ledger (-K dU + L), logged
        vector stepSource_;
        vector stepImplicitSource_;


public:

    // Constructors

        //- Reads the restart state of the start time, if any
        momentumLedger(const fvMesh& mesh, const scalar rhoFluid);

        momentumLedger(const momentumLedger&) = delete;
        void operator=(const momentumLedger&) = delete;


    // Member Functions

        //- The step in the coupling interval the start time was written at
        //  (0 for a restartable time)
        label stepInIntervalAtStart() const;

        //- A coupling interval's impulses: their sum and the sum of their
        //  magnitudes [N s]
        void addInterval(const vector& totalImpulse, const scalar sumMag);

        //- L^n, the explicit part the fluid receives back this step [m/s2]
        const volVectorField& owedSource() const
        {
            return ledger_;
        }

        //- End of the fluid step (stepInInterval: steps done in the current
        //  interval, 0 at its end): what the fluid received with the solved
        //  U, the ledger of the next step, the balance
        void correct
        (
            const vectorField& Fp,
            const scalarField& K,
            const scalarField& KAccel,
            const vectorField& Un,
            const vectorField& U0,
            const label stepInInterval,
            const label couplingInterval
        );

        //- |particles + fluid + owed| / sum of |J_i| (round-off: ~1e-15),
        //  at the given step of the interval
        scalar residual
        (
            const label stepInInterval,
            const label couplingInterval
        ) const;

        //- The residual of the last correct()
        scalar lastStepResidual() const
        {
            return lastStepResidual_;
        }

        //- |owed| / sum of |J_i|: what the implicit drag defers by one
        //  step (not a loss)
        scalar owedFraction() const;

        //- The implicit-drag part of the fluid's momentum along the
        //  particles' impulse, relative to it: the fraction a scheme
        //  without the ledger would fail to transfer (DPMFoam: -18 %)
        scalar implicitFraction() const;

        //- Cumulative impulses [N s]
        const vector& particleImpulse() const
        {
            return particleImpulse_;
        }
        const vector& fluidImpulse() const
        {
            return fluidImpulse_;
        }
        const vector& owedImpulse() const
        {
            return owed_;
        }

        //- The fluid's source of the last step [N], in all and the part
        //  from the implicit terms and the ledger
        const vector& stepSource() const
        {
            return stepSource_;
        }
        const vector& stepImplicitSource() const
        {
            return stepImplicitSource_;
        }

        //- The closing report (Info)
        void writeSummary(const bool implicitFluidAcceleration) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
