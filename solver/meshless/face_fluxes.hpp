#pragma once
// The run's choice of the meshless face flux: Scheme::face_fluxes_of with the Riemann solver,
// the limiter and MFV or MFM named by the run, picked once. Each dimension's choices (every
// solver x limiter x MFV/MFM) are compiled in their own file, face_fluxes_1d.cpp, _2d, _3d,
// so that they build in parallel and apart from the kernels' instantiations of the driver.
#include <string_view>

#include "solver/meshless/scheme.hpp"

namespace hydro::meshless {

/// The face fluxes of solver `riemann`, limiter `limiter` and MFM (`finite_mass`) or MFV;
/// Error for an unknown solver or limiter name.
template <int Dim>
typename Scheme<Dim>::FaceFluxes face_fluxes(std::string_view riemann, std::string_view limiter,
                                             bool finite_mass) {
  using F = typename Scheme<Dim>::FaceFluxes;
  return riemann::with_solver(riemann, [&]<class R>() {
    return reconstruction::with_limiter(limiter, [&]<class L>() -> F {
      if (finite_mass) return &Scheme<Dim>::template face_fluxes_of<R, L, true>;
      return &Scheme<Dim>::template face_fluxes_of<R, L, false>;
    });
  });
}

extern template Scheme<1>::FaceFluxes face_fluxes<1>(std::string_view, std::string_view, bool);
extern template Scheme<2>::FaceFluxes face_fluxes<2>(std::string_view, std::string_view, bool);
extern template Scheme<3>::FaceFluxes face_fluxes<3>(std::string_view, std::string_view, bool);

}  // namespace hydro::meshless
