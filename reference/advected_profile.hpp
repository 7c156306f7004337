#pragma once
// The exact solution of the linear advection equation q_t + a q_x = 0 on the periodic box:
// the scene's profile shifted by a t (AdvectionIC::value_at). The scalar q is reported as the
// density, as the advection runs store it.
#include <variant>

#include "reference/reference.hpp"
#include "solver/ic/scenes/advection.hpp"
#include "solver/scene.hpp"

namespace hydro::reference {

struct AdvectedProfileParams {
  AdvectionIC profile;
  double length = 1;  ///< the periodic box along x

  /// No keys of its own: the scene's advection initial condition and box.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    const AdvectionIC* ic = std::get_if<AdvectionIC>(&s.initial);
    k.check(ic != nullptr, "type", "advection needs initial.type = advection");
    if (ic) k.set_default(profile, *ic);
    k.set_default(length, s.box[0]);
  }
};

class AdvectedProfile final : public Reference {
 public:
  static constexpr std::string_view name = "advection";
  using Params = AdvectedProfileParams;

  explicit AdvectedProfile(const Params& p) : params_(p) {}
  /// q(x - a t) as the density; no velocity or pressure.
  FlowState at(const Point& x, double t) const override {
    check_point(x, t, "advection");
    return {params_.profile.value_at(x[0], params_.length, t), {0, 0, 0}, 0};
  }
  /// Continuous for the sine and the Gaussian; the square's edges are not reported.
  double jump_distance(const Point& x, double t) const override {
    check_point(x, t, "advection");
    return kNoJump;
  }

 private:
  Params params_;
};

}  // namespace hydro::reference
