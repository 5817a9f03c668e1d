#include "study/output/frame_writers.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>

namespace pneumap {

CsvFile::CsvFile(const std::string& path, const char* header) : path_(path) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error("cannot write " + path);
  std::fputs(header, f_);
  std::fputc('\n', f_);
}

CsvFile::CsvFile(const std::string& path, std::int64_t size) : path_(path) {
  std::error_code ec;
  const auto have = std::filesystem::file_size(path, ec);
  if (ec || static_cast<std::int64_t>(have) < size)
    throw std::runtime_error("cannot go on with " + path + ": it holds " + (ec ? std::string("nothing") :
                             std::to_string(have) + " bytes") + ", the checkpoint " + std::to_string(size));
  std::filesystem::resize_file(path, static_cast<std::uintmax_t>(size));
  f_ = std::fopen(path.c_str(), "a");
  if (!f_ || std::fseek(f_, 0, SEEK_END) != 0) throw std::runtime_error("cannot write " + path);
}

std::int64_t CsvFile::size() {
  std::fflush(f_);
  return static_cast<std::int64_t>(std::ftell(f_));
}

CsvFile::~CsvFile() {
  if (f_) std::fclose(f_);
}

void CsvFile::write(const fmt::memory_buffer& rows) {
  if (std::fwrite(rows.data(), 1, rows.size(), f_) != rows.size()) throw std::runtime_error("cannot write " + path_);
}

void CsvFile::flush() { std::fflush(f_); }

void FramesCsvWriter::write(double t, const std::vector<ParticleView>& ps) {
  fmt::memory_buffer buf;
  for (const ParticleView& p : ps)
    fmt::format_to(std::back_inserter(buf), "{},{},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g}\n", t, p.id, p.x, p.y,
                   p.vx, p.vy, p.omega);
  file_.write(buf);
}

void GasCsvWriter::write(double t, const GasSolver& gas, const std::vector<double>& eps) {
  const GasGrid& g = gas.grid();
  fmt::memory_buffer buf;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double u, v;
      gas.cell_velocity(i, j, u, v);
      fmt::format_to(std::back_inserter(buf), "{},{},{},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g},{:.6g}\n", t, i, j,
                     (i + 0.5) * g.h, (j + 0.5) * g.h, u, v, gas.p[g.cell(i, j)], eps[g.cell(i, j)]);
    }
  file_.write(buf);
}

VtkWriter::VtkWriter(const std::string& dir, double radius) : dir_(dir), radius_(radius) {
  std::filesystem::create_directories(std::filesystem::path(dir) / "vtk");
}

void VtkWriter::checkpoint(StateArchive& a) {
  a.section("vtk");
  for (auto* list : {&frames_, &gas_frames_}) {
    std::uint64_t n = list->size();
    a.io(n);
    if (a.loading()) list->resize(n);
    for (auto& [t, name] : *list) a.io(t), a.io(name);
  }
}

VtkWriter::~VtkWriter() {
  try {
    finish();
  } catch (...) {
  }
}

void VtkWriter::write(double t, const std::vector<ParticleView>& ps) {
  const std::string name = fmt::format("vtk/particles_{:05d}.vtp", frames_.size());
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "<PolyData>\n<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\">\n",
                 ps.size(), ps.size());
  fmt::format_to(out, "<PointData Scalars=\"id\" Vectors=\"velocity\">\n");
  fmt::format_to(out, "<DataArray type=\"Int32\" Name=\"id\" format=\"ascii\">\n");
  for (const auto& p : ps) fmt::format_to(out, "{} ", p.id);
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" "
                      "format=\"ascii\">\n");
  for (const auto& p : ps) fmt::format_to(out, "{:.6g} {:.6g} 0 ", p.vx, p.vy);
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"omega\" format=\"ascii\">\n");
  for (const auto& p : ps) fmt::format_to(out, "{:.6g} ", p.omega);
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < ps.size(); ++k) fmt::format_to(out, "{:.6g} ", radius_);
  fmt::format_to(out, "\n</DataArray>\n</PointData>\n<Points>\n"
                      "<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& p : ps) fmt::format_to(out, "{:.9g} {:.9g} 0 ", p.x, p.y);
  fmt::format_to(out, "\n</DataArray>\n</Points>\n<Verts>\n"
                      "<DataArray type=\"Int32\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < ps.size(); ++k) fmt::format_to(out, "{} ", k);
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Int32\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t k = 0; k < ps.size(); ++k) fmt::format_to(out, "{} ", k + 1);
  fmt::format_to(out, "\n</DataArray>\n</Verts>\n</Piece>\n</PolyData>\n</VTKFile>\n");
  std::ofstream f(std::filesystem::path(dir_) / name, std::ios::binary);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!f) throw std::runtime_error("cannot write " + (std::filesystem::path(dir_) / name).string());
  frames_.emplace_back(t, name);
}

void VtkWriter::write_gas(double t, const GasSolver& gas, const std::vector<double>& eps) {
  const GasGrid& g = gas.grid();
  const std::string name = fmt::format("vtk/gas_{:05d}.vti", gas_frames_.size());
  fmt::memory_buffer b;
  auto out = std::back_inserter(b);
  fmt::format_to(out,
                 "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                 "<ImageData WholeExtent=\"0 {} 0 {} 0 0\" Origin=\"0 0 0\" Spacing=\"{:.9g} {:.9g} 1\">\n"
                 "<Piece Extent=\"0 {} 0 {} 0 0\">\n<CellData Scalars=\"p\" Vectors=\"velocity\">\n",
                 g.nx, g.ny, g.h, g.h, g.nx, g.ny);
  fmt::format_to(out, "<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      double u, v;
      gas.cell_velocity(i, j, u, v);
      fmt::format_to(out, "{:.6g} {:.6g} 0 ", u, v);
    }
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"p\" format=\"ascii\">\n");
  for (int c = 0; c < g.nx * g.ny; ++c) fmt::format_to(out, "{:.6g} ", gas.p[c]);
  fmt::format_to(out, "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"eps\" format=\"ascii\">\n");
  for (int c = 0; c < g.nx * g.ny; ++c) fmt::format_to(out, "{:.6g} ", eps[c]);
  fmt::format_to(out, "\n</DataArray>\n</CellData>\n</Piece>\n</ImageData>\n</VTKFile>\n");
  std::ofstream f(std::filesystem::path(dir_) / name, std::ios::binary);
  f.write(b.data(), static_cast<std::streamsize>(b.size()));
  if (!f) throw std::runtime_error("cannot write " + (std::filesystem::path(dir_) / name).string());
  gas_frames_.emplace_back(t, name);
}

static void write_collection(const std::filesystem::path& path,
                             const std::vector<std::pair<double, std::string>>& frames) {
  std::ofstream f(path);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  for (const auto& [t, name] : frames)
    f << fmt::format("<DataSet timestep=\"{:.6f}\" part=\"0\" file=\"{}\"/>\n", t, name);
  f << "</Collection>\n</VTKFile>\n";
}

void VtkWriter::finish() {
  if (finished_) return;
  finished_ = true;
  write_collection(std::filesystem::path(dir_) / "particles.pvd", frames_);
  if (!gas_frames_.empty()) write_collection(std::filesystem::path(dir_) / "gas.pvd", gas_frames_);
}

}  // namespace pneumap
