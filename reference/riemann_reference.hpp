#pragma once
// The exact Riemann solution (reference/exact_riemann.hpp) as a Reference: a plane
// discontinuity normal to `axis` at x0, sampled along that axis anywhere in 1D, 2D or 3D.
// The velocity components along the other axes are advected passively: they take the value
// of the side of the contact the point lies on (Toro 2009, section 4.8).
#include <optional>
#include <variant>
#include <vector>

#include "reference/exact_riemann.hpp"
#include "reference/reference.hpp"
#include "solver/error.hpp"
#include "solver/gas/gas_state.hpp"
#include "solver/ic/scenes/riemann.hpp"
#include "solver/scene.hpp"

namespace hydro::reference {

/// The exact Riemann problem: `left` for x[axis] < x0 at t = 0, `right` beyond (Sod's
/// problem by default).
struct ExactRiemannParams {
  double gamma = 1.4;
  int axis = 0;
  double x0 = 0.5;
  /// Optional so that a case gives each whole or not at all (keeping the default).
  std::optional<GasState> left = GasState{1.0, {0, 0, 0}, 1.0};
  std::optional<GasState> right = GasState{0.125, {0, 0, 0}, 0.1};

  /// Case keys reference.x0, left, right: those of a riemann initial condition (a plane along
  /// x) by default, required for a scene without them (initial.type = file); gamma the scene's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.set_default(gamma, s.gamma);
    const RiemannIC* ic = std::get_if<RiemannIC>(&s.initial);
    k.check(!ic || !ic->circular, "type",
            "exact-riemann needs a plane discontinuity, not initial.circular");
    k.check(!ic || ic->axis == 0, "type", "exact-riemann compares along x: needs initial.axis = 0");
    if (ic) {
      k.set_default(x0, ic->x0);
      k.set_default(left, ic->left);
      k.set_default(right, ic->right);
    }
    k.real(x0, {"x0", "position of the discontinuity along x", range::in(0, s.box[0]), !ic,
                "<initial.x0>"});
    k.table(left, {"left", "gas state for x < x0", {}, !ic, "<initial.left>"});
    k.table(right, {"right", "gas state for x > x0", {}, !ic, "<initial.right>"});
  }
};

class RiemannReference final : public Reference {
 public:
  static constexpr std::string_view name = "exact-riemann";
  using Params = ExactRiemannParams;

  /// Throws Error as the constructor below, and for a missing state.
  explicit RiemannReference(const Params& p)
      : RiemannReference(p.gamma, flow_state(p.left), flow_state(p.right), p.x0, p.axis) {}
  /// `left` for x[axis] < x0, `right` beyond; axis in 0..2. Throws Error as ExactRiemann does,
  /// and for a bad axis.
  RiemannReference(double gamma, const FlowState& left, const FlowState& right, double x0,
                   int axis);

  FlowState at(const Point& x, double t) const override;
  /// Distance along the axis to the nearest shock or contact (rarefactions are continuous).
  double jump_distance(const Point& x, double t) const override;

  const ExactRiemann& exact() const { return exact_; }
  /// The speeds of the discontinuities of the solution: shocks and the contact (where the
  /// density or the transverse velocity jumps), in increasing order.
  const std::vector<double>& jump_speeds() const { return jump_speeds_; }

 private:
  static FlowState flow_state(const std::optional<GasState>& s) {
    if (!s) throw Error("exact-riemann: a state (reference.left or right) is missing");
    return {s->rho, s->v, s->p};
  }

  FlowState left_, right_;
  double x0_;
  int axis_;
  ExactRiemann exact_;
  std::vector<double> jump_speeds_;
};

}  // namespace hydro::reference
