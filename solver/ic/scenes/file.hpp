#pragma once
// Particles read from an IC file: a SWIFT / GADGET HDF5 IC or the seed's ASCII particle IC
// (ic::particles_from_file). The case loader reads the file into Scene::particles, so the
// scene has no state of its own: only particle methods run it, and its reference takes its
// parameters from [reference] (exact-riemann: reference.x0, left, right).
#include <string>
#include <string_view>

namespace hydro {

struct FileIC {
  static constexpr std::string_view name = "file";
  std::string path;  ///< as the case gives it; the loader resolves it

  template <class K>
  void keys(K& k) {
    k.text(path, {"path",
                  "the IC file (SWIFT / GADGET HDF5 or the seed's ASCII particle format), "
                  "relative to the case file's folder (to the working folder in --set)",
                  {},
                  true});
  }
};

}  // namespace hydro
