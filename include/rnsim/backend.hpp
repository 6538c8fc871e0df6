/// @file
/// The two backends rnsim's stack runs on: planar robots (base attitude phi, task
/// dimension 2) and spatial ones (base quaternion, task dimension 3, or 6 with an
/// orientation). Everything above the floating-base terms takes one of these.
#pragma once

namespace rnsim {

/// Which backend reads a plan or a sweep.
enum class Backend { Planar, Spatial };

/// Name of a backend as plans (`model.backend`) and docs spell it.
inline const char* backendName(Backend b) { return b == Backend::Planar ? "planar" : "spatial"; }

}  // namespace rnsim
