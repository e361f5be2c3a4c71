// Small ODE integrators over Eigen fixed-size state vectors (header-only; states are tiny).
#pragma once

namespace throwkit {

//! One classical Runge-Kutta 4 step of dx/dt = f(t, x) from (t, x) over h [s].
template <class State, class Rhs>
State rk4_step(const Rhs& f, double t, const State& x, double h) {
  const State k1 = f(t, x);
  const State k2 = f(t + 0.5 * h, State(x + 0.5 * h * k1));
  const State k3 = f(t + 0.5 * h, State(x + 0.5 * h * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

}  // namespace throwkit
