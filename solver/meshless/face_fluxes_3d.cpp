#include "solver/meshless/face_fluxes.hpp"

namespace hydro::meshless {

template Scheme<3>::FaceFluxes face_fluxes<3>(std::string_view, std::string_view, bool);

}  // namespace hydro::meshless
