#pragma once
// The parameters of the meshless schemes mfv and mfm (case keys meshless.*).
#include "solver/keys.hpp"
#include "solver/names.hpp"

namespace hydro {

/// How the meshless face areas are closed. Hopkins 2015's eq. 18 areas sum to zero around a
/// particle only on centrally symmetric neighbourhoods (lattices); `laplacian` adds to each
/// A_ij the antisymmetric w_ij (lambda_i - lambda_j) with the lambda_i that make every
/// sum_j A_ij zero (solver/meshless/face_closure.hpp), so that a uniform state stays uniform
/// on any arrangement.
enum class FaceClosure { none, laplacian };
inline constexpr NameTable<FaceClosure, 2> face_closure_names{
    {{"none", FaceClosure::none}, {"laplacian", FaceClosure::laplacian}}};

/// Parameters of the meshless schemes mfv and mfm (case keys `meshless.*`; Hopkins 2015).
/// The cell limiter (off by default) scales each particle's gradient first; the slope limiter
/// of MethodChoice::limiter then acts on each face; Hopkins' pairwise limiter (his appendix B,
/// psi_1 = 1/2, psi_2 = 1/4) last bounds the face values by the pair.
struct MeshlessOptions {
  /// Hopkins 2015's per-particle (cell-wise) slope limiter with beta = 1, as GIZMO and SWIFT
  /// apply it: each primitive's gradient is scaled so that its extrapolation to the farthest
  /// face stays within the neighbours' range of that primitive.
  bool cell_limiter = false;
  bool pairwise_limiter = true;
  /// Condition number of the gradient matrix E_i above which particle i falls back to the
  /// SPH-style gradient and face area (GIZMO's CONDITION_NUMBER_DANGER is 1e3).
  double condition_limit = 1e3;
  /// Above this condition number (or without a neighbour in some direction) E_i is
  /// degenerate: the run ends unstable.
  double degenerate_limit = 1e10;
  FaceClosure face_closure = FaceClosure::none;
  /// Dual energy (Bryan et al. 1995's eta): where the thermal energy E - m v^2 / 2 is below
  /// this fraction of E, the pressure comes from the entropy P / rho^gamma carried with the
  /// mass instead. 0: off (the pressure always from E).
  double dual_energy = 0;

  template <class K>
  void keys(K& k) {
    k.boolean(cell_limiter, {"cell_limiter",
                             "Hopkins' per-particle gradient limiter before sweep.limiter: "
                             "no face value beyond the neighbours' range (Hopkins 2015)"});
    k.boolean(pairwise_limiter, {"pairwise_limiter",
                                 "Hopkins' pairwise limiter after sweep.limiter "
                                 "(Hopkins 2015, appendix B)"});
    k.real(condition_limit, {"condition_limit",
                             "condition number of E_i above which the "
                             "SPH-style gradient is used",
                             range::at_least(1)});
    k.real(degenerate_limit, {"degenerate_limit",
                              "condition number of E_i above which the run "
                              "ends unstable, >= condition_limit",
                              range::at_least(1)});
    k.check(degenerate_limit >= condition_limit, "degenerate_limit",
            "must be >= meshless.condition_limit");
    k.choice(face_closure, face_closure_names,
             {"face_closure",
              "none (Hopkins 2015 eq. 18 areas) or laplacian (areas corrected so "
              "that sum_j A_ij = 0 on any arrangement: a uniform state stays "
              "uniform)"});
    k.real(dual_energy, {"dual_energy",
                         "thermal fraction of the total energy below which the "
                         "pressure comes from the entropy carried with the mass "
                         "(Bryan et al. 1995); 0 is off",
                         range::in_right_open(0, 1)});
  }
};

}  // namespace hydro
