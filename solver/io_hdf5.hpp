#pragma once
// HDF5 output: ParaView snapshots (HDF5 + one XDMF sidecar) and checkpoints holding the whole
// state of a run. Both iterate the particle field registry (Particles::fields()).
#include <map>
#include <string>

#include "solver/particles.hpp"
#include "solver/series.hpp"

namespace fracsph::solver {

// Everything a checkpoint holds besides the registered particle fields.
struct CheckpointMeta {
  std::map<std::string, double> scalars;     // step, time, dt, neighbour builds, schedules' state …
  std::map<std::string, std::string> texts;  // scene name, canonical parameters, dt limit …
  TimeSeries series;                         // samples so far (the stop rule's history)
};

// Writes DIR/snapshot_NNNNNN.h5 with the fields flagged kInSnapshot (positions as one N×3
// dataset "position", velocity as "velocity", the rest by name) and rewrites DIR/snapshots.xdmf,
// a temporal collection over all snapshots in DIR so far, that ParaView opens.
void write_snapshot(const std::string& dir, long index, const Particles& p, double time, long step);

// Writes every field flagged kInCheckpoint and the metadata, atomically (temporary file, fsync,
// rename): a crash during the write leaves the previous checkpoint intact.
void write_checkpoint(const std::string& path, const Particles& p, const CheckpointMeta& meta);

// Restores what write_checkpoint wrote; fields not in the checkpoint are resized and zeroed.
// Throws std::runtime_error naming the file and what is missing or inconsistent.
void read_checkpoint(const std::string& path, Particles& p, CheckpointMeta& meta);

}  // namespace fracsph::solver
