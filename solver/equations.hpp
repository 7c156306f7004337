#pragma once
// The equations a method solves and a scene is a problem of: the Euler equations of an ideal
// gas, or the linear advection equation of a scalar (the grid's advection baselines).
#include "solver/names.hpp"

namespace hydro {

enum class Equations { euler, advection };
inline constexpr NameTable<Equations, 2> equations_names{
    {{"euler", Equations::euler}, {"advection", Equations::advection}}};

}  // namespace hydro
