/// @file
/// The spatial (3D) backend, header-only: model and builder, rotations, kinematics,
/// dynamics (CRBA, RNEA, ABA), momentum and energy, the reduced model (base translation
/// eliminated). Everything is in namespace rnsim::spatial with the planar backend's
/// algorithm names. Conventions: docs/spatial.md.
#pragma once

#include "rnsim/spatial/algebra.hpp"
#include "rnsim/spatial/data.hpp"
#include "rnsim/spatial/dynamics.hpp"
#include "rnsim/spatial/kinematics.hpp"
#include "rnsim/spatial/model.hpp"
#include "rnsim/spatial/momentum.hpp"
#include "rnsim/spatial/reduced.hpp"
#include "rnsim/spatial/rotation.hpp"
#include "rnsim/spatial/terms.hpp"
