/// @file
/// Umbrella header of the header-only core: model, algorithms and controllers.
#pragma once

#include "rnsim/errors.hpp"
#include "rnsim/math/dual.hpp"
#include "rnsim/model/data.hpp"
#include "rnsim/model/model.hpp"
#include "rnsim/algorithm/kinematics.hpp"
#include "rnsim/algorithm/dynamics.hpp"
#include "rnsim/algorithm/momentum.hpp"
#include "rnsim/algorithm/reduced.hpp"
#include "rnsim/version.hpp"
#include "rnsim/control/rns.hpp"
#include "rnsim/control/split.hpp"
#include "rnsim/control/quintic.hpp"
#include "rnsim/control/wheel.hpp"
#include "rnsim/control/servo.hpp"
#include "rnsim/control/diagnostics.hpp"
#include "rnsim/control/laws.hpp"
