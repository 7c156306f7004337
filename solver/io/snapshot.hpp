#pragma once
// HDF5 snapshots in the SWIFT / GADGET-HDF5 layout of DESIGN.md: group Header (BoxSize,
// Time, Dimension, NumPart_ThisFile, NumPart_Total), group PartType0 (Coordinates,
// Velocities, Masses, Densities, InternalEnergies, Pressures, SmoothingLengths, ParticleIDs)
// and, for grid runs, group Grid with the cell shape.
#include <filesystem>

#include "solver/snapshot.hpp"

namespace hydro::io {

/// Writes `snapshot` to `path` (through a temporary file and a rename, so a reader never
/// sees half a file). Throws Error naming the path on failure.
void write_snapshot(const Snapshot& snapshot, const std::filesystem::path& path);

/// Reads a snapshot written by write_snapshot or a SWIFT-style IC file. Throws Error naming
/// the file and the dataset that is missing or inconsistent.
Snapshot read_snapshot(const std::filesystem::path& path);

}  // namespace hydro::io
