"""Predictor–corrector leapfrog (thesis §2.6, spec seed-sph §1.12 and §4 item 14).

With a^n evaluated at x^n from the predicted u^n:
  u^{n+1/2} = u^n + ½Δt a^n (first step) or u^{n-1/2} + Δt a^n,   x^{n+1} = x^n + Δt u^{n+1/2},
  u^{n+1} = u^{n+1/2} + ½Δt a^n (the predictor of the next step, also the output velocity).
With the continuity equation, ρ^{n+1} = ρ^n + Δt(3/2 ρ̇^n − 1/2 ρ̇^{n−1}) (Adams–Bashforth 2).
Positions are wrapped into [0, L) on periodic axes. The time step itself is the minimum of the
viscous, body-force and acoustic limits (config.sph_params, eq. 2.6.4-2.6.5). ``damping`` < 1
scales the new velocities during an optional settling phase (dynamic relaxation).
With the transport-velocity formulation (Adami, Hu & Adams 2013) the drift uses
ũ^{n+1/2} = u^{n+1/2} + ½Δt a_b^n (a_b: sph/momentum.py), and ũ − u is kept for the stress A of
the next step.
"""

import taichi as ti


def make_leapfrog(state, periodic, lengths, continuity: bool, shifting: bool = False,
                  predictor: bool = True, transport: bool = False):
    """``advance(i, dt, first, damping)``; with ``shifting`` the particle also moves by
    state.shift (sph/shifting.py) after the drift. ``predictor=False`` (RKL2 viscous stages,
    sph/viscous_stepping.py, whose a is the mean over the kick) keeps u^{n+1} = u^{n+1/2}: the
    ½Δt a extrapolation would overshoot the modes the stages damp stiffly. ``transport`` drifts
    with the transport velocity and keeps ũ − u in state.transport."""
    x, u, v_half, a, rho = state.x, state.u, state.v_half, state.a, state.rho
    shift, offset, background = state.shift, state.transport, state.background_acc
    drho, drho_prev = (state.drho, state.drho_prev) if continuity else (None, None)
    px, py = periodic
    lx, ly = lengths

    @ti.func
    def advance(i, dt, first, damping):
        ai = a[i]
        vh = v_half[i] + dt * ai
        if first:
            vh = u[i] + 0.5 * dt * ai
        xi = x[i] + dt * vh
        if ti.static(transport):
            offset[i] = 0.5 * dt * background[i]
            xi += dt * offset[i]
        if ti.static(shifting):
            xi += shift[i]
        if ti.static(px):
            xi[0] -= lx * ti.floor(xi[0] / lx)
        if ti.static(py):
            xi[1] -= ly * ti.floor(xi[1] / ly)
        x[i] = xi
        v_half[i] = damping * vh
        if ti.static(predictor):
            u[i] = damping * (vh + 0.5 * dt * ai)
        else:
            u[i] = damping * vh
        if ti.static(continuity):
            rate = 1.5 * drho[i] - 0.5 * drho_prev[i]
            if first:
                rate = drho[i]
            rho[i] += dt * rate
            drho_prev[i] = drho[i]

    return advance
