#include "solver/meshless/face_fluxes.hpp"

namespace hydro::meshless {

template Scheme<2>::FaceFluxes face_fluxes<2>(std::string_view, std::string_view, bool);

}  // namespace hydro::meshless
