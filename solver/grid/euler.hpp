#pragma once
// The Euler equations on a grid line (internal to solver/grid): the system (conserved state,
// signal speed, reflection) and the three face-flux schemes grid-godunov, grid-muscl and
// grid-waf, each plugged into the one sweep of sweep.hpp, with the Riemann solver R and the
// limiter L as template parameters (chosen once per run).
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "solver/error.hpp"
#include "solver/gas/ideal_gas.hpp"
#include "solver/grid/sweep.hpp"
#include "solver/reconstruction/limiters.hpp"
#include "solver/riemann/riemann.hpp"

namespace hydro::grid {

/// The Euler equations of an ideal gas in Dim dimensions, state U = (rho, rho v, E).
template <int Dim>
struct Euler {
  using State = Conserved<Dim>;
  IdealGas gas;

  /// U with the velocity component along `axis` reversed: the mirror state of a wall.
  State reflect(State u, int axis) const {
    u.momentum[axis] = -u.momentum[axis];
    return u;
  }
};

/// True for a finite state of positive density and pressure.
template <int Dim>
bool physical(const Primitive<Dim>& w) {
  return w.rho > 0 && w.p > 0 && std::isfinite(w.rho) && std::isfinite(w.p) && w.v.allFinite();
}

/// Why a primitive state is unphysical, or empty if it is fine.
template <int Dim>
std::string unphysical(const Primitive<Dim>& w) {
  if (physical(w)) return {};
  std::ostringstream why;
  why.precision(17);
  if (!std::isfinite(w.rho) || !std::isfinite(w.p) || !w.v.allFinite())
    why << "non-finite state (rho " << w.rho << ", p " << w.p << ")";
  else if (!(w.rho > 0))
    why << "non-positive density " << w.rho;
  else if (!(w.p > 0))
    why << "non-positive pressure " << w.p;
  return why.str();
}

/// The primitive states of a whole line (ghosts included), checked.
template <int Dim>
void to_primitive(const IdealGas& gas, const Line<Conserved<Dim>>& line,
                  std::vector<Primitive<Dim>>& w) {
  w.resize(line.u.size());
  for (std::size_t i = 0; i < line.u.size(); ++i) {
    w[i] = gas.to_primitive(line.u[i]);
    if (!physical(w[i])) throw LineFailure{static_cast<int>(i) - kGhosts, unphysical(w[i])};
  }
}

/// The unit normal of `axis`.
template <int Dim>
Vec<Dim> normal(int axis) {
  Vec<Dim> n = Vec<Dim>::Zero();
  n[axis] = 1;
  return n;
}

/// The Riemann flux through a face of a line between two states that passed physical(), so
/// without the Riemann solver's own input checks; a solver error (the exact solver not
/// converging) becomes a LineFailure at the cell left of the face.
template <class R, int Dim>
Conserved<Dim> face_flux(const IdealGas& gas, const Primitive<Dim>& l, const Primitive<Dim>& r,
                         const Vec<Dim>& n, int left_cell) {
  try {
    const riemann::Flux f =
        riemann::flux_unchecked<R>(gas, {l.rho, l.v.dot(n), l.p}, {r.rho, r.v.dot(n), r.p});
    return riemann::with_transverse(f, l, r, n);
  } catch (const std::exception& e) {
    throw LineFailure{left_cell, e.what()};
  }
}

/// First-order Godunov upwind: the Riemann flux of the two cell averages (Toro 2009, 6.2).
template <int Dim, class R>
struct GodunovScheme {
  using State = Conserved<Dim>;
  IdealGas gas;
  std::vector<Primitive<Dim>> w;

  void fluxes(int axis, double /*dt_dx*/, Line<Conserved<Dim>>& line) {
    to_primitive(gas, line, w);
    const Vec<Dim> n = normal<Dim>(axis);
    for (int f = 0; f <= line.n; ++f) {
      const auto l = static_cast<std::size_t>(kGhosts + f - 1);
      line.flux[static_cast<std::size_t>(f)] = face_flux<R>(gas, w[l], w[l + 1], n, f - 1);
    }
  }
};

/// MUSCL-Hancock (Toro 2009, section 14.4): limited linear reconstruction of the primitive
/// variables, boundary values evolved by half a step with the physical flux
/// (U^{L,R} += dt/(2 dx) (F(W^L) - F(W^R)), Toro 14.4.1 step II), then the Riemann flux of
/// the evolved values at each face.
template <int Dim, class R, class L>
struct MusclScheme {
  using State = Conserved<Dim>;
  IdealGas gas;
  std::vector<Primitive<Dim>> w, low, high;  ///< cell averages and evolved face values

  void fluxes(int axis, double dt_dx, Line<Conserved<Dim>>& line) {
    to_primitive(gas, line, w);
    const Vec<Dim> n = normal<Dim>(axis);
    low.resize(w.size());
    high.resize(w.size());
    // Cells kGhosts - 1 .. kGhosts + n: every cell next to an interior face.
    for (std::size_t i = kGhosts - 1; i <= static_cast<std::size_t>(kGhosts + line.n); ++i) {
      const Primitive<Dim>&wm = w[i - 1], &wc = w[i], &wp = w[i + 1];
      Primitive<Dim> half;  // half the limited slope
      using reconstruction::limited_slope;
      half.rho = 0.5 * limited_slope<L>(wc.rho - wm.rho, wp.rho - wc.rho);
      for (int d = 0; d < Dim; ++d)
        half.v[d] = 0.5 * limited_slope<L>(wc.v[d] - wm.v[d], wp.v[d] - wc.v[d]);
      half.p = 0.5 * limited_slope<L>(wc.p - wm.p, wp.p - wc.p);
      const Primitive<Dim> wl{wc.rho - half.rho, wc.v - half.v, wc.p - half.p};
      const Primitive<Dim> wr{wc.rho + half.rho, wc.v + half.v, wc.p + half.p};
      const int cell = static_cast<int>(i) - kGhosts;
      if (!(wl.rho > 0 && wl.p > 0 && wr.rho > 0 && wr.p > 0))
        throw LineFailure{cell, "reconstruction: " + unphysical(wl.rho > 0 && wl.p > 0 ? wr : wl)};
      const Conserved<Dim> ul = gas.to_conserved(wl), ur = gas.to_conserved(wr);
      const Conserved<Dim> change =
          (0.5 * dt_dx) * (gas.flux(wl, ul.energy, n) - gas.flux(wr, ur.energy, n));
      low[i] = gas.to_primitive(ul + change);
      high[i] = gas.to_primitive(ur + change);
      if (!physical(low[i]) || !physical(high[i]))
        throw LineFailure{cell,
                          "evolved face value: " + unphysical(physical(low[i]) ? high[i] : low[i])};
    }
    for (int f = 0; f <= line.n; ++f) {
      const auto l = static_cast<std::size_t>(kGhosts + f - 1);
      line.flux[static_cast<std::size_t>(f)] = face_flux<R>(gas, high[l], low[l + 1], n, f - 1);
    }
  }
};

/// Toro's weighted average flux with a flux limiter (Toro 2009, section 14.3, eq. 14.54 with
/// the TVD form 14.3.3): F = (F_0 + F_3)/2 - 1/2 sum_k sign(c_k) A_k (F_k - F_{k-1}) over the
/// three waves k of the Riemann problem at the face, c_k = dt S_k / dx, A_k the WAF limiter
/// of the density jump ratio across wave k (upwind face over local face). A rarefaction is
/// represented by the mean of its head and tail speeds.
template <int Dim, class R, class L>
struct WafScheme {
  using State = Conserved<Dim>;
  IdealGas gas;
  struct Face {
    std::array<double, 3> speed{};         ///< left wave, contact, right wave
    std::array<double, 3> jump{};          ///< density jump across each wave
    std::array<Conserved<Dim>, 4> flux{};  ///< in the four regions, left to right
  };
  std::vector<Primitive<Dim>> w;
  std::vector<Face> faces;  ///< faces[j] between cells j and j + 1

  void fluxes(int axis, double dt_dx, Line<Conserved<Dim>>& line) {
    to_primitive(gas, line, w);
    const Vec<Dim> n = normal<Dim>(axis);
    faces.resize(w.size() - 1);
    for (std::size_t j = 0; j + 1 < w.size(); ++j)
      faces[j] = solve_face(w[j], w[j + 1], n, static_cast<int>(j) - kGhosts);
    for (int f = 0; f <= line.n; ++f) {
      const auto j = static_cast<std::size_t>(kGhosts + f - 1);
      const Face& face = faces[j];
      Conserved<Dim> flux = 0.5 * (face.flux[0] + face.flux[3]);
      for (std::size_t k = 0; k < 3; ++k) {
        const double c = dt_dx * face.speed[k];
        if (c == 0) continue;
        const Face& upwind = faces[c > 0 ? j - 1 : j + 1];
        const double a = reconstruction::waf_limiter<L>(
            reconstruction::jump_ratio(upwind.jump[k], face.jump[k]), c);
        flux -= (0.5 * (c > 0 ? a : -a)) * (face.flux[k + 1] - face.flux[k]);
      }
      line.flux[static_cast<std::size_t>(f)] = flux;
    }
  }

  Face solve_face(const Primitive<Dim>& l, const Primitive<Dim>& r, const Vec<Dim>& n,
                  int left_cell) const {
    const double ul = l.v.dot(n), ur = r.v.dot(n);
    const riemann::State sl{l.rho, ul, l.p}, sr{r.rho, ur, r.p};
    Face face;
    try {
      const riemann::Star star = riemann::solve<R>(gas, sl, sr);
      face.speed = {0.5 * (star.left_head + star.left_tail), star.u,
                    0.5 * (star.right_head + star.right_tail)};
      // The star states, sampled inside their regions (for HLLC its own star states).
      const riemann::State star_l =
          riemann::sample<R>(gas, sl, sr, star, 0.5 * (star.left_tail + star.u)).w;
      const riemann::State star_r =
          riemann::sample<R>(gas, sl, sr, star, 0.5 * (star.u + star.right_tail)).w;
      const Vec<Dim> tl = l.v - ul * n, tr = r.v - ur * n;  // transverse velocities
      const Primitive<Dim> region[4] = {l,
                                        {star_l.rho, tl + star_l.u * n, star_l.p},
                                        {star_r.rho, tr + star_r.u * n, star_r.p},
                                        r};
      for (std::size_t k = 0; k < 4; ++k) face.flux[k] = gas.flux(region[k], n);
      face.jump = {star_l.rho - l.rho, star_r.rho - star_l.rho, r.rho - star_r.rho};
    } catch (const std::exception& e) {
      throw LineFailure{left_cell, e.what()};
    }
    return face;
  }
};

}  // namespace hydro::grid
