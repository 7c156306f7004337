#pragma once
// Density-entropy SPH (Springel & Hernquist 2002) as a scheme of the particle driver: its
// fields, its pair interactions and its per-particle hooks, nothing else (the loops are the
// driver's). Smoothing lengths come from the number density n_i h_i^nu = eta^nu (seed eqs.
// 43-44); the density is the kernel sum rho_i = sum_j m_j W(r_ij, h_i); the thermodynamic
// variable is the entropic function A = p / rho^gamma.
//
// Equations of motion from the Lagrangian L = sum m (v^2 / 2 - u(rho, A)) with the constraint
// n_i h_i^nu = const (Springel & Hernquist 2002, eqs. 5-8, generalised to the number-density
// constraint as in Hopkins 2013, eq. 7): d rho_i / d x_k = sum_j (m_j - c_i) grad_k W(h_i)
// with the grad-h term c_i = (d rho_i / d h_i) / (d n_i / d h_i + nu n_i / h_i); for equal
// masses m_j - c_i = m f_i, f_i = [1 + h_i/(nu rho_i) d rho_i/d h_i]^-1 (S&H eq. 8). Then
//   m_i dv_i/dt = -sum_j [ m_i (m_j - c_i) P_i / rho_i^2 dW(h_i) + m_j (m_i - c_j) P_j /
//                 rho_j^2 dW(h_j) + m_i m_j Pi_ij (dW(h_i) + dW(h_j)) / 2 ] dx / r,
// each pair term exactly antisymmetric (momentum to round-off), and
//   dA_i/dt = (gamma - 1) / rho_i^(gamma-1) * 1/2 sum_j m_j Pi_ij v_ij . grad W_bar (S&H eq. 10),
// zero without viscosity (entropy conserved in smooth flow).
#include <algorithm>
#include <cmath>
#include <string_view>
#include <vector>

#include "solver/gas/ideal_gas.hpp"
#include "solver/particles/pair.hpp"
#include "solver/particles/particles.hpp"
#include "solver/sph/options.hpp"

namespace hydro::sph {

/// The SPH fields beyond the core particle arrays.
template <int Dim>
struct Fields : particles::FieldArrays<Fields<Dim>> {
  std::vector<double> A, A_dot, A_pred;  ///< entropic function, its rate, its predicted value
  /// Acceleration; the leapfrog velocity w (v_n+1/2 after the first kick, v_n+1 after the
  /// second). The core array v holds the velocity the pairs see: w, or after a drift w
  /// predicted half a kick ahead (so that wall ghosts mirror the velocity pairs use).
  std::vector<Vec<Dim>> a, w;
  std::vector<double> rho;               ///< kernel-sum density
  std::vector<double> grad_h;            ///< c_i of the grad-h term (a mass)
  std::vector<double> div_v, curl_v;     ///< SPH estimates (Monaghan 1992 eq. 4.1 form)
  std::vector<double> P, c, P_hat;       ///< pressure, sound speed, m P / rho^2
  std::vector<double> alpha, alpha_dot;  ///< viscosity alpha (Morris-Monaghan: evolved)
  std::vector<double> alpha_eff;         ///< alpha times the Balsara factor
  std::vector<double> u;                 ///< specific internal energy (for conduction)
  std::vector<double> rho_gm1;           ///< rho^(gamma - 1): P = A rho rho_gm1
  std::vector<double> v_sig;             ///< largest signal velocity over the neighbours

  template <class F>
  void each(F&& f) {
    f(A), f(A_dot), f(A_pred), f(a), f(w), f(rho), f(grad_h), f(div_v), f(curl_v), f(P);
    f(c), f(P_hat), f(alpha), f(alpha_dot), f(alpha_eff), f(u), f(rho_gm1), f(v_sig);
  }
};

/// The scheme's parameters; its functions are the phases of particles::Scheme.
template <int Dim>
struct Scheme {
  using Fields = sph::Fields<Dim>;
  using P = particles::Particles<Dim, Fields>;
  using Pair = particles::Pair<Dim>;
  static constexpr bool needs_gradient_pass = false;

  IdealGas gas;
  SphOptions options;
  double cfl = 0.3;

  bool balsara() const { return options.balsara && Dim > 1; }
  bool conduction() const { return options.conduction > 0; }

  struct DensitySum {
    double rho = 0, n = 0, rho_h = 0, n_h = 0, div = 0;
    Vec<Dim == 3 ? 3 : 1> curl = Vec < Dim == 3 ? 3 : 1 > ::Zero();
  };
  struct ForceSum {
    Vec<Dim> F = Vec<Dim>::Zero();  ///< m_i dv_i/dt
    double visc = 0;                ///< sum_j m_j Pi_ij v_ij . grad W_bar
    double du = 0;                  ///< conduction: du_i/dt
    double v_sig = 0;
  };

  void init(P&, std::size_t) const {}

  /// rho, n and their h-derivatives (seed eqs. 24, 34); div v and curl v
  /// (Monaghan 1992, eq. 4.1 and its curl analogue: sum_j m_j v_ij op grad W_ij(h_i)).
  void density_pair(DensitySum& s, const P& p, const Pair& pr) const {
    const double m = p.m[pr.j];
    s.rho += m * pr.W_i;
    s.n += pr.W_i;
    s.rho_h += m * pr.dWdh_i;
    s.n_h += pr.dWdh_i;
    if (pr.r > 0) {
      const Vec<Dim> v_ij = p.v[pr.i] - p.v[pr.j];
      const double g = m * pr.dW_i / pr.r;  // grad W = dW/dr dx / r
      s.div += g * v_ij.dot(pr.dx);
      if constexpr (Dim == 2)
        s.curl[0] += g * (v_ij[0] * pr.dx[1] - v_ij[1] * pr.dx[0]);
      else if constexpr (Dim == 3)
        s.curl += g * Vec<3>(v_ij[1] * pr.dx[2] - v_ij[2] * pr.dx[1],
                             v_ij[2] * pr.dx[0] - v_ij[0] * pr.dx[2],
                             v_ij[0] * pr.dx[1] - v_ij[1] * pr.dx[0]);
    }
  }

  void end_density(P& p, std::size_t i, const DensitySum& s) const {
    auto& f = p.fields;
    f.rho[i] = s.rho;
    f.grad_h[i] = s.rho_h / (s.n_h + Dim * s.n / p.h[i]);
    f.div_v[i] = -s.div / s.rho;
    f.curl_v[i] = s.curl.norm() / s.rho;
  }

  /// Pressure, sound speed, the Balsara factor (Balsara 1995, eq. 5.1 with the 1e-4 c / h
  /// floor) and the Morris & Monaghan 1997 (eq. 11) alpha rate
  /// d alpha / dt = -(alpha - alpha_min) / tau + max(-div v, 0), tau = h / (alpha_decay c).
  void prepare_force(P& p, std::size_t i) const {
    auto& f = p.fields;
    const double rho = f.rho[i];
    f.rho_gm1[i] = std::pow(rho, gas.gamma - 1);  // the particle's one pow per step
    f.P[i] = f.A_pred[i] * rho * f.rho_gm1[i];
    f.c[i] = std::sqrt(gas.gamma * f.P[i] / rho);
    f.P_hat[i] = p.m[i] * f.P[i] / (rho * rho);
    f.u[i] = f.P[i] / ((gas.gamma - 1) * rho);
    double B = 1;
    if (balsara()) {
      const double div = std::abs(f.div_v[i]);
      const double denominator = div + f.curl_v[i] + 1e-4 * f.c[i] / p.h[i];
      B = denominator > 0 ? div / denominator : 1;
    }
    f.alpha_eff[i] = f.alpha[i] * B;
    f.alpha_dot[i] = 0;
    if (options.alpha_switch == ViscositySwitch::morris_monaghan) {
      const double tau = p.h[i] / (options.alpha_decay * f.c[i]);
      f.alpha_dot[i] = -(f.alpha[i] - options.alpha_min) / tau + std::max(-f.div_v[i], 0.0);
    }
  }

  /// What a pair contributes to both particles' sums: F_ij (the pair term of the equations of
  /// motion, header), the symmetric viscous heating factor Pi_ij v_ij . grad W_bar and the
  /// antisymmetric conduction factor alpha_u v_sig^u (u_i - u_j) / rho_bar dW_bar/dr,
  /// v_sig^u = sqrt(|P_i - P_j| / rho_bar) (Price 2008, eqs. 28, 30), each times m_j for i.
  struct ForceTerm {
    Vec<Dim> F = Vec<Dim>::Zero();
    double visc = 0, du = 0, v_sig = 0;
  };

  ForceTerm force_term(const P& p, const Pair& pr) const {
    const auto& f = p.fields;
    const std::size_t i = pr.i, j = pr.j;
    const double m_i = p.m[i], m_j = p.m[j];
    const Vec<Dim> v_ij = p.v[i] - p.v[j];
    const double inv_r = 1 / pr.r;
    const double vdx = v_ij.dot(pr.dx);
    const double w = std::min(vdx * inv_r, 0.0);
    ForceTerm t;
    t.v_sig = f.c[i] + f.c[j] - options.beta * w;
    const double rho_sum = f.rho[i] + f.rho[j];
    const double dW_bar = 0.5 * (pr.dW_i + pr.dW_j);
    double scalar =
        f.P_hat[i] * (m_j - f.grad_h[i]) * pr.dW_i + f.P_hat[j] * (m_i - f.grad_h[j]) * pr.dW_j;
    if (w < 0) {  // approaching: Pi_ij = -alpha v_sig w / rho_bar
      const double Pi = -0.5 * (f.alpha_eff[i] + f.alpha_eff[j]) * t.v_sig * w / rho_sum;
      scalar += (m_i * m_j) * Pi * dW_bar;
      t.visc = Pi * vdx * inv_r * dW_bar;
    }
    t.F = (-scalar * inv_r) * pr.dx;
    if (conduction()) {
      const double v_sig_u = std::sqrt(std::abs(f.P[i] - f.P[j]) * 2 / rho_sum);
      t.du = options.conduction * v_sig_u * (f.u[i] - f.u[j]) * 2 / rho_sum * dW_bar;
    }
    return t;
  }

  /// F_ji = -F_ij and the antisymmetric conduction change sign for the upper particle.
  void add_force(ForceSum& s, const P& p, std::size_t, std::size_t other, const ForceTerm& t,
                 bool lower) const {
    const double m = p.m[other];
    if (lower) {
      s.F += t.F;
      s.du += m * t.du;
    } else {
      s.F -= t.F;
      s.du -= m * t.du;
    }
    s.visc += m * t.visc;
    s.v_sig = std::max(s.v_sig, t.v_sig);
  }

  void end_force(P& p, std::size_t i, const ForceSum& s) const {
    auto& f = p.fields;
    f.a[i] = s.F / p.m[i];
    const double to_A = (gas.gamma - 1) / f.rho_gm1[i];  // dA = to_A du
    f.A_dot[i] = to_A * (0.5 * s.visc + s.du);
    f.v_sig[i] = std::max(s.v_sig, 2 * f.c[i]);
  }

  /// Kick: w, A and alpha advance over dt with the rates of the last force pass; v = w.
  void kick(P& p, std::size_t i, double dt) const {
    auto& f = p.fields;
    f.w[i] += dt * f.a[i];
    p.v[i] = f.w[i];
    f.A[i] += dt * f.A_dot[i];
    if (options.alpha_switch == ViscositySwitch::morris_monaghan)
      f.alpha[i] = std::clamp(f.alpha[i] + dt * f.alpha_dot[i], options.alpha_min, options.alpha);
  }

  /// Drift: x over dt at the (half-kicked) velocity w; v and A predicted to the end of the
  /// drift, one half kick ahead, for the next force pass (Springel 2005, sect. 4.1).
  void drift(P& p, std::size_t i, double dt) const {
    auto& f = p.fields;
    p.x[i] += dt * f.w[i];
    p.v[i] = f.w[i] + 0.5 * dt * f.a[i];
    f.A_pred[i] = f.A[i] + 0.5 * dt * f.A_dot[i];
  }

  /// dt_i = cfl h_i / v_sig,i: h in the Dehnen & Aly convention (support H = Gamma h), v_sig,i
  /// the largest c_i + c_j - beta w_ij over the neighbours, at least 2 c_i (Monaghan 1997;
  /// Springel 2005, eq. 16).
  double time_step(const P& p, std::size_t i) const { return cfl * p.h[i] / p.fields.v_sig[i]; }

  /// What is unphysical about particle i after a force pass, if anything.
  std::string_view check(const P& p, std::size_t i) const {
    const auto& f = p.fields;
    if (!(f.rho[i] > 0) || !std::isfinite(f.rho[i])) return "non-positive or non-finite density";
    if (!(f.A_pred[i] >= 0) || !std::isfinite(f.P[i])) return "negative or non-finite pressure";
    if (!f.a[i].allFinite() || !std::isfinite(f.A_dot[i])) return "non-finite acceleration";
    return {};
  }
};

}  // namespace hydro::sph
