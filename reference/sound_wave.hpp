#pragma once
// A linear sound wave on a uniform gas (rho0, p0, at rest): the solution of the Euler
// equations linearised about that state (Landau & Lifshitz, Fluid Mechanics, section 64),
// along `axis` with wave number k = 2 pi / L and sound speed c = sqrt(gamma p0 / rho0):
//   travelling right: d = A sin(k (x - c t)),  rho = rho0 (1 + d), v = c d, p = p0 (1 + gamma d);
//   standing: rho = rho0 (1 + A sin(k x) cos(k c t)), v = -c A cos(k x) sin(k c t),
//             p = p0 (1 + gamma A sin(k x) cos(k c t)).
// The full equations differ by terms of relative size 2|A| (the quadratic terms rho' v',
// v v_x, ...), and a travelling wave steepens into a shock at t = 2 / ((gamma + 1) k c |A|).
// |A| <= 1e-2 keeps the neglected terms below 2% of the linear ones; larger is an Error.
#include <variant>

#include "reference/reference.hpp"
#include "solver/ic/scenes/sound_wave.hpp"

namespace hydro::reference {

struct SoundWaveParams {
  int axis = 0;  ///< the direction of propagation: 0, 1 or 2
  double gamma = 5.0 / 3.0;
  double rho0 = 1;
  double p0 = 1;
  double amplitude = 1e-4;  ///< A, relative density amplitude, |A| <= 1e-2
  double wavelength = 1;    ///< L
  bool standing = false;    ///< false: travelling towards +axis

  /// Case keys reference.*: gamma the scene's; the rest default to a sound-wave initial
  /// condition's.
  template <class K>
  void keys(K& k) {
    const auto& s = k.scene();
    k.set_default(gamma, s.gamma);
    const SoundWaveIC* ic = std::get_if<SoundWaveIC>(&s.initial);
    if (ic) k.set_default(axis, ic->axis), k.set_default(rho0, ic->rho0);
    if (ic) k.set_default(p0, ic->p0), k.set_default(amplitude, ic->amplitude);
    if (ic) k.set_default(wavelength, ic->wavelength), k.set_default(standing, ic->standing);
    k.integer(axis, {"axis", "direction", range::in(0, s.dimension - 1), !ic, "<initial.axis>"});
    k.real(rho0, {"rho0", "background density", range::positive(), !ic, "<initial.rho0>"});
    k.real(p0, {"p0", "background pressure", range::positive(), !ic, "<initial.p0>"});
    k.real(amplitude, {"amplitude", "A", range::in(-1e-2, 1e-2), !ic, "<initial.amplitude>"});
    k.real(wavelength,
           {"wavelength", "wavelength", range::positive(), !ic, "<initial.wavelength>"});
    k.boolean(standing, {"standing", "standing wave", {}, !ic, "<initial.standing>"});
  }
};

class SoundWave final : public Reference {
 public:
  static constexpr std::string_view name = "sound-wave";
  using Params = SoundWaveParams;
  static constexpr double kMaxAmplitude = 1e-2;

  /// Throws Error for a bad axis, gamma <= 1, rho0, p0 or wavelength <= 0, or |A| > 1e-2.
  explicit SoundWave(const SoundWaveParams& params);

  FlowState at(const Point& x, double t) const override;
  /// The linear wave is smooth: infinity.
  double jump_distance(const Point& x, double t) const override;

  double sound_speed() const { return c_; }

 private:
  SoundWaveParams params_;
  double k_ = 0, c_ = 0;
};

}  // namespace hydro::reference
