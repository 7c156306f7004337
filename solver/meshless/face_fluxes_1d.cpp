#include "solver/meshless/face_fluxes.hpp"

namespace hydro::meshless {

template Scheme<1>::FaceFluxes face_fluxes<1>(std::string_view, std::string_view, bool);

}  // namespace hydro::meshless
