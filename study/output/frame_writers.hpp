#pragma once
// Recorded frames: frames.csv (docs/cli.md) and ParaView files (one
// XML PolyData .vtp per frame and a .pvd collection with their times).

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
  ~CsvFile();
  CsvFile(const CsvFile&) = delete;
  CsvFile& operator=(const CsvFile&) = delete;
  void write(const fmt::memory_buffer& rows);
  void flush();

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
};

// frames.csv: t,id,x,y,vx,vy,omega, one row per particle per frame.
class FramesCsvWriter {
 public:
  explicit FramesCsvWriter(const std::string& path) : file_(path, "t,id,x,y,vx,vy,omega") {}
  void write(double t, const std::vector<ParticleView>& particles);
  void flush() { file_.flush(); }

 private:
  CsvFile file_;
};

// gas.csv: t,i,j,x,y,u,v,p,eps, one row per fluid cell per recorded frame
// (cell-centre velocity from the staggered faces).
class GasCsvWriter {
 public:
  explicit GasCsvWriter(const std::string& path) : file_(path, "t,i,j,x,y,u,v,p,eps") {}
  void write(double t, const GasSolver& gas, const std::vector<double>& porosity);
  void flush() { file_.flush(); }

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

 private:
  std::string dir_;
  double radius_;
  std::vector<std::pair<double, std::string>> frames_, gas_frames_;
  bool finished_ = false;
};

}  // namespace pneumap
