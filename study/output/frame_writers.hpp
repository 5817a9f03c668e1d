#pragma once
// Recorded frames: frames.csv (docs/cli.md) and ParaView files (one
// XML PolyData .vtp per frame and a .pvd collection with their times).

#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <string>
#include <vector>

#include "engine/simulation.hpp"

namespace pneumap {

// A CSV file written a frame at a time; throws std::runtime_error when it
// cannot be opened or written.
class CsvFile {
 public:
  CsvFile(const std::string& path, const char* header);
  // Goes on with a file written before (a restart): cut back to `size`
  // bytes, what it held at the checkpoint, and appended to from there.
  CsvFile(const std::string& path, std::int64_t size);
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  void write(const fmt::memory_buffer& rows);
  void flush();
  // Bytes written so far (flushed first).
  std::int64_t size();

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

// frames.csv: t,id,x,y,vx,vy,omega, one row per particle per frame.
class FramesCsvWriter {
 public:
  explicit FramesCsvWriter(const std::string& path) : file_(path, "t,id,x,y,vx,vy,omega") {}
  FramesCsvWriter(const std::string& path, std::int64_t size) : file_(path, size) {}
  void write(double t, const std::vector<ParticleView>& particles);
  void flush() { file_.flush(); }
  std::int64_t size() { return file_.size(); }

 private:
  CsvFile file_;
};

// gas.csv: t,i,j,x,y,u,v,p,eps, one row per fluid cell per recorded frame
// (cell-centre velocity from the staggered faces).
class GasCsvWriter {
 public:
  explicit GasCsvWriter(const std::string& path) : file_(path, "t,i,j,x,y,u,v,p,eps") {}
  GasCsvWriter(const std::string& path, std::int64_t size) : file_(path, size) {}
  void write(double t, const GasSolver& gas, const std::vector<double>& porosity);
  void flush() { file_.flush(); }
  std::int64_t size() { return file_.size(); }

 private:
  CsvFile file_;
};

class VtkWriter {
 public:
  // Writes DIR/vtk/particles_NNNNN.vtp per frame and DIR/particles.pvd.
  VtkWriter(const std::string& dir, double radius);
  ~VtkWriter();
  void write(double t, const std::vector<ParticleView>& particles);
  // The gas cells as ImageData (DIR/vtk/gas_NNNNN.vti, DIR/gas.pvd): cell
  // data velocity, p and eps.
  void write_gas(double t, const GasSolver& gas, const std::vector<double>& porosity);
  void finish();  // writes the .pvd collections; called by the destructor too
  // The frames written so far, for a checkpoint (the .vtp and .vti files
  // are on disk; a restart writes the next ones and the collections).
  void checkpoint(StateArchive& a);

 private:
  std::string dir_;
  double radius_;
  std::vector<std::pair<double, std::string>> frames_, gas_frames_;
  bool finished_ = false;
};

}  // namespace pneumap
