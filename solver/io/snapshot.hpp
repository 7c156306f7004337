#pragma once
// HDF5 snapshots in the SWIFT / GADGET-HDF5 layout of DESIGN.md: group Header (BoxSize,
// Time, Dimension, NumPart_ThisFile, NumPart_Total), group PartType0 (Coordinates,
// Velocities, Masses, Densities, InternalEnergies, Pressures, SmoothingLengths, ParticleIDs)
// and, for grid runs, group Grid with the cell shape.
#include <filesystem>
#include <string>

#include "solver/snapshot.hpp"

namespace hydro::io {

/// Writes `snapshot` to `path` (through a temporary file and a rename, so a reader never
/// sees half a file). Throws EnvironmentError naming the path when the file cannot be written
/// (no temporary file is left behind).
void write_snapshot(const Snapshot& snapshot, const std::filesystem::path& path);

/// The bytes write_snapshot writes to `path` (named in its errors), built in memory: what a
/// worker rank without the output folder sends to rank 0 (verification/mpi_farm.hpp).
std::string snapshot_image(const Snapshot& snapshot, const std::filesystem::path& path);

/// What a reader needs from a file: particles (an IC: coordinates, velocities, masses) or a
/// whole gas state (also densities, internal energies and pressures, e.g. a reference).
enum class Needs { particles, state };

/// Reads a snapshot written by write_snapshot or a SWIFT-style IC file, checking presence,
/// type, shape, finiteness and physical range of every dataset it reads (coordinates inside
/// the box; masses, densities, smoothing lengths > 0; energies, pressures >= 0). Throws Error
/// "FILE: dataset 'PartType0/X': what" (or attribute 'Header/X') naming the first problem.
/// The file is read by a child process that sends the snapshot back: HDF5 1.10 trusts the sizes
/// and offsets a file stores, and on some damaged files reads or writes out of bounds inside
/// the library (found by fuzzing), which then ends that child, not this process: Error
/// "FILE: the HDF5 library failed on this file (...)".
Snapshot read_snapshot(const std::filesystem::path& path, Needs needs = Needs::particles);

/// read_snapshot in this process, for files on which HDF5 is known not to fail (the fuzz
/// target runs it on every input read_snapshot's child survived).
Snapshot read_snapshot_in_this_process(const std::filesystem::path& path,
                                       Needs needs = Needs::particles);

}  // namespace hydro::io
