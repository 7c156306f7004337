#pragma once
// What a case's scene fixes, whatever the method: dimension, gas, box and boundaries, the
// initial condition, the sources and (particle methods) the arrangement.
#include <array>
#include <cstdint>
#include <variant>
#include <vector>
#include "solver/names.hpp"
#include "solver/sources/config.hpp"

namespace hydro {

enum class Boundary { periodic, reflective, transmissive };
inline constexpr NameTable<Boundary, 3> boundary_names{{{"periodic", Boundary::periodic},
                                                        {"reflective", Boundary::reflective},
                                                        {"transmissive", Boundary::transmissive}}};

/// How particle methods place their particles before a scene's profile is applied (case key
/// `initial.arrangement`; grid methods ignore it). A new arrangement: one value here and one
/// case in ic::arranged.
enum class Arrangement { cubic, hexagonal, random, glass };
inline constexpr NameTable<Arrangement, 4> arrangement_names{{{"cubic", Arrangement::cubic},
                                                              {"hexagonal", Arrangement::hexagonal},
                                                              {"random", Arrangement::random},
                                                              {"glass", Arrangement::glass}}};

/// A uniform gas state (the unused velocity components of lower dimensions stay zero).
struct GasState {
  double rho = 1;
  std::array<double, 3> v{0, 0, 0};
  double p = 1;
};

/// Two states separated by a plane x_axis = x0, or by a circle (sphere) of radius `radius`
/// around the box centre when `circular` (left = inside).
struct RiemannIC {
  int axis = 0;
  double x0 = 0.5;
  bool circular = false;
  double radius = 0.25;
  GasState left, right;
};

/// Uniform slabs along `axis`: states[k] between interfaces[k - 1] and interfaces[k] (the box
/// faces at the ends), for problems of more than two states, e.g. the interacting blast waves
/// of Woodward & Colella 1984 (JCP 54, 115, section IVa).
struct PiecewiseIC {
  int axis = 0;
  std::vector<double> interfaces;  ///< increasing, inside the box
  std::vector<GasState> states;    ///< interfaces.size() + 1 states, from low to high
};

/// A uniform gas.
struct UniformIC {
  GasState state;
};

/// The scalar profile of the linear advection equation q_t + a q_x = 0, periodic in x.
struct AdvectionIC {
  enum class Profile { sine, gaussian, square } profile = Profile::sine;
  double velocity = 1;   ///< advection speed a
  double amplitude = 1;  ///< height of the profile above `base`
  double base = 0;       ///< background value
  double width = 0.1;    ///< Gaussian sigma, or half width of the square
};

/// The Sedov-Taylor point explosion: a uniform gas (rho0, background pressure p0, at rest)
/// with the blast energy deposited as a Gaussian of width `radius` about `centre`:
///   p = p0 + (gamma - 1) E_dep exp(-r^2 / (2 radius^2)) / (2 pi radius^2)^(dim/2),
/// E_dep = E in 2D and 3D and 2E in 1D (Kamm & Timmes 2007: the 1D E is per unit area on one
/// side of the plane). Sampled at cell centres, the midpoint rule gives the deposited energy
/// to a relative 2 exp(-2 pi^2 radius^2 / dx^2) (1e-8 at radius = dx); with `centre` in a
/// corner and reflective walls through it, the box holds the 1/2^dim share of a full blast.
/// With radius_cells > 0 the width is radius_cells times the run's spacing (cell size or mean
/// particle spacing along x): the deposition shrinks with the resolution, so the runs converge
/// to the point blast of the reference instead of to a blast of fixed finite width.
struct SedovIC {
  double rho0 = 1;
  double p0 = 1e-6;
  double energy = 1;
  double radius = 0.01;
  double radius_cells = 0;
  std::array<double, 3> centre{0, 0, 0};
};

/// Noh's implosion (Noh 1987, section 4): a uniform gas rho0 streaming with speed u0 towards
/// `centre` (plane, axis or point by dimension), pressure p0 (the problem's zero, made tiny).
struct NohIC {
  double rho0 = 1;
  double u0 = 1;
  double p0 = 1e-6;
  std::array<double, 3> centre{0, 0, 0};
};

/// The Gresho-Chan vortex (Liska & Wendroff 2003, section 4.4) about `centre` in the x-y
/// plane: v_phi = 5r, 2 - 5r, 0 and the balancing pressure about p0 at the centre.
struct GreshoIC {
  double rho0 = 1;
  double p0 = 5;
  std::array<double, 3> centre{0.5, 0.5, 0};
};

/// A linear sound wave (Landau & Lifshitz section 64) along `axis` at t = 0, d = A sin(k x):
/// rho = rho0 (1 + d), v = c d (travelling) or 0 (standing), p = p0 (1 + gamma d).
struct SoundWaveIC {
  int axis = 0;
  double rho0 = 1;
  double p0 = 1;
  double amplitude = 1e-4;
  double wavelength = 1;
  bool standing = false;
};

/// The smooth Kelvin-Helmholtz shear layers of McNally, Lyra & Passy 2012 (ApJS 201, 18,
/// eqs. 1-4) in the unit-periodic y: bands rho2, u2 for 1/4 < y < 3/4 and rho1, u1 outside,
/// joined by exponential profiles of width `width`, uniform pressure p, seeded with
/// v_y = amplitude sin(2 pi x / wavelength).
struct KelvinHelmholtzIC {
  double rho1 = 1, rho2 = 2;
  double u1 = 0.5, u2 = -0.5;
  double width = 0.025;
  double p = 2.5;
  double amplitude = 0.01;
  double wavelength = 0.5;
};

/// An isothermal atmosphere at rest: rho = rho0 exp(-d / H), p = p0 exp(-d / H), H = p0 /
/// (rho0 g), with d = x_axis - y0 (a constant gravity g to -axis) or, `mirrored`, d =
/// |x_axis - y0| (the two halves of a radial field pointing to y0). Hydrostatic: dp/dd = -rho g.
struct HydrostaticIC {
  int axis = 1;
  double g = 1;
  double rho0 = 1;
  double p0 = 1;
  double y0 = 0;
  bool mirrored = false;
};

using InitialCondition = std::variant<RiemannIC, UniformIC, AdvectionIC, SedovIC, NohIC, GreshoIC,
                                      SoundWaveIC, KelvinHelmholtzIC, HydrostaticIC, PiecewiseIC>;

/// What the case's scene fixes, independent of the sweep point.
struct Scene {
  int dimension = 1;
  double gamma = 5.0 / 3.0;
  double t_end = 0.1;
  std::array<double, 3> box{1, 1, 1};
  /// boundary[axis][side], side 0 = low, 1 = high.
  std::array<std::array<Boundary, 2>, 3> boundary{};
  InitialCondition initial;
  Sources sources;
  Arrangement arrangement = Arrangement::cubic;  ///< particle methods only
  std::uint64_t seed = 1;  ///< of Arrangement::random and glass (its random start)
  /// Times in [0, t_end], increasing, at which a run shows its state to RunConfig::observe;
  /// steps are cut to end on them, as on t_end.
  std::vector<double> output_times;
};

}  // namespace hydro
