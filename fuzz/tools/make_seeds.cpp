// Writes fuzz seeds in the formats of the fuzz targets (fuzz/*_fuzzer.cpp):
//   make_seeds synthetic OUT_DIR        small clouds, patches and point sets made here
//   make_seeds real OUT_DIR CLOUD...    pieces of real clouds (a window or the middle points)
// Each writes OUT_DIR/<target>/<name>. The synthetic seeds are committed in fuzz/corpus/; the
// real ones are derived at run time (scripts/fuzz.sh) and never committed.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/fitting/patch_fit.h"
#include "foothold/io/cloud_io.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/patch_json.h"
#include "foothold/io/pcd.h"
#include "foothold/io/ply.h"
#include "foothold/patch/sampling.h"
#include "support/lzf_reference.h"

namespace fs = std::filesystem;

namespace {

using Bytes = std::vector<std::byte>;

void Write(const fs::path& path, const void* data, std::size_t size) {
  fs::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) throw std::runtime_error("cannot write " + path.string());
}
void Write(const fs::path& path, const Bytes& b) { Write(path, b.data(), b.size()); }
void Write(const fs::path& path, const std::string& s) { Write(path, s.data(), s.size()); }

std::string Num(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.9g", v);
  return buffer;
}

// The PCD header of a cloud with FIELDS x y z [rgba] and the given DATA.
std::string PcdHeader(const foothold::PointCloud& c, const std::string& data) {
  const bool colour = c.HasColour();
  const Eigen::Quaterniond& q = c.sensor_orientation;
  std::string h = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  h += colour ? "FIELDS x y z rgba\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
              : "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  h += "WIDTH " + std::to_string(c.width) + "\nHEIGHT " + std::to_string(c.height) + "\n";
  h += "VIEWPOINT " + Num(c.sensor_origin.x()) + " " + Num(c.sensor_origin.y()) + " " +
       Num(c.sensor_origin.z()) + " " + Num(q.w()) + " " + Num(q.x()) + " " + Num(q.y()) + " " +
       Num(q.z()) + "\n";
  h += "POINTS " + std::to_string(c.size()) + "\nDATA " + data + "\n";
  return h;
}

std::string PcdAscii(const foothold::PointCloud& c) {
  std::string s = PcdHeader(c, "ascii");
  for (std::size_t i = 0; i < c.size(); ++i) {
    const Eigen::Vector3f& p = c.points[i];
    s += Num(p.x()) + " " + Num(p.y()) + " " + Num(p.z());
    if (c.HasColour()) s += " " + std::to_string(c.rgba[i]);
    s += "\n";
  }
  return s;
}

template <typename T>
void Append(Bytes* out, T value) {
  const auto* p = reinterpret_cast<const std::byte*>(&value);
  out->insert(out->end(), p, p + sizeof(T));
}

Bytes PcdCompressed(const foothold::PointCloud& c) {
  Bytes raw;  // field by field
  for (int axis = 0; axis < 3; ++axis) {
    for (const Eigen::Vector3f& p : c.points) Append(&raw, p[axis]);
  }
  for (const std::uint32_t rgba : c.rgba) Append(&raw, rgba);
  const Bytes block = foothold::test::LzfCompressReference(raw);
  const std::string header = PcdHeader(c, "binary_compressed");
  Bytes out(reinterpret_cast<const std::byte*>(header.data()),
            reinterpret_cast<const std::byte*>(header.data() + header.size()));
  Append(&out, static_cast<std::uint32_t>(block.size()));
  Append(&out, static_cast<std::uint32_t>(raw.size()));
  out.insert(out.end(), block.begin(), block.end());
  return out;
}

void WriteCloudSeeds(const fs::path& out, const std::string& name, const foothold::PointCloud& c) {
  Write(out / "pcd" / (name + "_binary.pcd"), foothold::EncodePcd(c));
  Write(out / "pcd" / (name + "_ascii.pcd"), PcdAscii(c));
  Write(out / "pcd" / (name + "_compressed.pcd"), PcdCompressed(c));
  Write(out / "ply" / (name + "_ascii.ply"), foothold::EncodePly(c, foothold::PlyFormat::kAscii));
  Write(out / "ply" / (name + "_le.ply"),
        foothold::EncodePly(c, foothold::PlyFormat::kBinaryLittleEndian));
  Write(out / "ply" / (name + "_be.ply"),
        foothold::EncodePly(c, foothold::PlyFormat::kBinaryBigEndian));
}

// fit_fuzzer input: options, then mode 1 (int16 coordinates of 0.1 mm) with up to 128 points.
Bytes FitSeed(const std::vector<Eigen::Vector3d>& points_W, const Eigen::Vector3d& viewpoint_W,
              int surface_choice, int robust_loss) {
  Bytes b;
  auto int16 = [&](double v) {
    Append(&b, static_cast<std::int16_t>(std::clamp(std::lround(v * 1e4), -32767L, 32767L)));
  };
  b.push_back(static_cast<std::byte>(surface_choice));
  b.push_back(static_cast<std::byte>(robust_loss));
  b.push_back(std::byte{1});  // constrain_apex
  b.push_back(std::byte{0});  // plane boundary: circle
  for (int i = 0; i < 3; ++i) {
    b.push_back(std::byte{1});  // Physical(): scale 1e-4
    int16(viewpoint_W[i]);
  }
  b.push_back(std::byte{1});   // max_points 0 (all)
  b.push_back(std::byte{9});   // min_points 10
  b.push_back(std::byte{49});  // max_iterations 50
  b.push_back(std::byte{1});   // mode 1
  const std::size_t n = std::min<std::size_t>(points_W.size(), 128);
  b.push_back(static_cast<std::byte>(n));
  for (std::size_t i = 0; i < n; ++i) {
    for (int axis = 0; axis < 3; ++axis) int16(points_W[i][axis]);
  }
  return b;
}

// contact_fuzzer input: a patch (raw doubles), a foot, a query.
Bytes ContactSeed(const foothold::Patch& patch, int foot_kind, double a, double b_size) {
  Bytes b;
  auto number = [&](double v) {
    b.push_back(std::byte{24});  // raw double
    Append(&b, v);
  };
  b.push_back(static_cast<std::byte>(patch.surface()));
  b.push_back(static_cast<std::byte>(patch.boundary().type()));
  const std::vector<double> k = patch.CurvatureList();
  number(k[0]);
  number(k.size() > 1 ? k[1] : 0.0);
  const auto d = patch.boundary().parameters();
  for (std::size_t i = 0; i < 5; ++i) number(i < d.size() ? d[i] : 0.0);
  for (int i = 0; i < 3; ++i) number(patch.pose().r()[i]);
  for (int i = 0; i < 3; ++i) number(patch.pose().t()[i]);
  b.push_back(static_cast<std::byte>(foot_kind));  // 1 rect, 2 sphere
  number(a);
  if (foot_kind == 1) number(b_size);
  b.push_back(std::byte{0});  // no yaw
  b.push_back(std::byte{1});  // heading
  number(1.0);
  number(0.5);
  number(0.0);
  b.push_back(std::byte{0});  // no offset
  b.push_back(std::byte{0});  // default tolerance
  b.push_back(std::byte{0});  // default threshold
  b.push_back(std::byte{1});  // a cloud of 8 points near the apex
  b.push_back(std::byte{8});
  for (int i = 0; i < 8 * 3; ++i) {
    b.push_back(std::byte{2});  // scale 1e-3
    Append(&b, static_cast<std::int16_t>((i * 37) % 200 - 100));
  }
  for (int i = 0; i < 5; ++i) number(0.05 + 0.01 * i);  // hx, hy, yaw, offset
  return b;
}

std::vector<foothold::Patch> SyntheticPatches() {
  using foothold::Boundary;
  using foothold::Patch;
  using foothold::Pose;
  using foothold::SurfaceType;
  const Pose tilted(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(0.5, -0.25, 1.0));
  return {
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.15), Pose()),
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Rectangle(0.2, 0.1), tilted),
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Quad(0.1, 0.12, 0.09, 0.11, 1.0), tilted),
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Ellipse(0.2, 0.1), tilted),
      Patch(SurfaceType::kEllipticParaboloid, {1.5, 3.0}, Boundary::Ellipse(0.12, 0.08), tilted),
      Patch(SurfaceType::kHyperbolicParaboloid, {-2.0, 1.0}, Boundary::Ellipse(0.1, 0.1), tilted),
      Patch(SurfaceType::kCylindricParaboloid, {0, -4.0}, Boundary::Rectangle(0.1, 0.08), tilted),
      Patch(SurfaceType::kCircularParaboloid, {2.0, 2.0}, Boundary::Circle(0.1), tilted),
      Patch(SurfaceType::kSphere, {-5.0, -5.0}, Boundary::Circle(0.15), tilted),
      Patch(SurfaceType::kSphere, {10.0, 10.0}, Boundary::Circle(0.1), Pose()),
      Patch(SurfaceType::kCylinder, {0, -6.0}, Boundary::Rectangle(0.2, 0.16), tilted),
  };
}

void Synthetic(const fs::path& out) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);
  // Clouds: unorganized with colour, organized with NaN holes, and empty.
  foothold::PointCloud small;
  for (int i = 0; i < 12; ++i) {
    small.points.emplace_back(0.1f * i, -0.05f * i, 1.0f + 0.01f * (i % 3));
    small.rgba.push_back(0xff000000u | (0x10203u * static_cast<std::uint32_t>(i)));
  }
  small.width = 12;
  small.sensor_origin = Eigen::Vector3d(0.1, 0.2, 0.3);
  small.sensor_orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  small.has_viewpoint = true;
  WriteCloudSeeds(out, "small_rgba", small);
  foothold::PointCloud grid;
  grid.width = 5;
  grid.height = 4;
  for (std::uint32_t r = 0; r < grid.height; ++r) {
    for (std::uint32_t c = 0; c < grid.width; ++c) {
      const float nan = std::numeric_limits<float>::quiet_NaN();
      grid.points.push_back((r + c) % 7 == 3 ? Eigen::Vector3f(nan, nan, nan)
                                             : Eigen::Vector3f(0.01f * c, 0.01f * r, 2.0f));
    }
  }
  WriteCloudSeeds(out, "organized_nan", grid);
  foothold::PointCloud empty;
  WriteCloudSeeds(out, "empty", empty);

  // Patches: one file per type, a bare array, a {"patches": [...]} file with extra fields.
  const std::vector<foothold::Patch> patches = SyntheticPatches();
  foothold::PatchFile all;
  all.extra = {{"source", "make_seeds"}, {"version", 1}};
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const foothold::Patch& p = patches[i];
    const std::string name = std::string(foothold::ToString(p.surface())) + "_" +
                             std::string(foothold::ToString(p.boundary().type())) + "_" +
                             std::to_string(i);
    Write(out / "patch_json" / (name + ".json"), foothold::PatchToJson(p).dump(2) + "\n");
    all.patches.push_back({p, {{"id", i}, {"residual", 0.001 * static_cast<double>(i)}}});
    Write(out / "contact" / (name + "_rect.bin"), ContactSeed(p, 1, 0.2, 0.1));
    Write(out / "contact" / (name + "_sphere.bin"), ContactSeed(p, 2, 0.03, 0));

    // Fit: 120 noisy samples of the patch, seen from 1 m above the apex.
    std::vector<Eigen::Vector3d> points;
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto [lo, hi] = p.boundary().BoundingBox();
    while (points.size() < 120) {
      const Eigen::Vector2d uv(0.5 * (lo.x() + hi.x()) + 0.5 * (hi.x() - lo.x()) * u(rng),
                               0.5 * (lo.y() + hi.y()) + 0.5 * (hi.y() - lo.y()) * u(rng));
      if (!p.boundary().Contains(uv)) continue;
      points.push_back(p.SurfacePointWorld(uv) + p.apex_normal_W() * noise(rng));
    }
    const Eigen::Vector3d viewpoint = p.apex_W() + p.apex_normal_W();
    Write(out / "fit" / (name + ".bin"), FitSeed(points, viewpoint, 0, static_cast<int>(i % 3)));
  }
  Write(out / "patch_json" / "all.json", foothold::FormatPatches(all));
  nlohmann::json array = nlohmann::json::array();
  for (const foothold::Patch& p : patches) array.push_back(foothold::PatchToJson(p));
  Write(out / "patch_json" / "array.json", array.dump() + "\n");
  // Degenerate point sets for the fit: collinear, coincident, 5 points.
  std::vector<Eigen::Vector3d> line, same, five;
  for (int i = 0; i < 30; ++i) line.emplace_back(0.01 * i, 0.02 * i, 1.0);
  for (int i = 0; i < 30; ++i) same.emplace_back(0.5, 0.5, 1.0);
  for (int i = 0; i < 5; ++i) five.emplace_back(0.01 * i, 0.01 * (i % 2), 1.0);
  Write(out / "fit" / "collinear.bin", FitSeed(line, Eigen::Vector3d::Zero(), 1, 0));
  Write(out / "fit" / "coincident.bin", FitSeed(same, Eigen::Vector3d::Zero(), 2, 0));
  Write(out / "fit" / "five.bin", FitSeed(five, Eigen::Vector3d::Zero(), 0, 0));
}

// A piece of a real cloud: an 8 x 6 window in the middle of an organized cloud, or 48 points
// from the middle of an unorganized one (viewpoint and colour kept).
foothold::PointCloud Piece(const foothold::PointCloud& c) {
  foothold::PointCloud piece = c;
  piece.points.clear();
  piece.rgba.clear();
  auto take = [&](std::size_t i) {
    piece.points.push_back(c.points[i]);
    if (c.HasColour()) piece.rgba.push_back(c.rgba[i]);
  };
  if (c.IsOrganized() && c.width >= 8 && c.height >= 6) {
    piece.width = 8;
    piece.height = 6;
    const std::size_t r0 = c.height / 2, c0 = c.width / 2;
    for (std::size_t r = r0; r < r0 + 6; ++r) {
      for (std::size_t col = c0; col < c0 + 8; ++col) take(r * c.width + col);
    }
  } else {
    const std::size_t n = std::min<std::size_t>(48, c.size());
    for (std::size_t i = 0; i < n; ++i) take(c.size() / 2 + i - n / 2);
    piece.width = static_cast<std::uint32_t>(n);
    piece.height = 1;
  }
  return piece;
}

void Real(const fs::path& out, const std::vector<fs::path>& files) {
  for (const fs::path& file : files) {
    foothold::PointCloud cloud;
    try {
      if (file.extension() == ".png") {
        foothold::CloudReadOptions options;  // TUM RGB-D defaults (shared/data/real/SOURCES.md)
        options.depth_units_per_meter = 5000;
        options.intrinsics = foothold::PinholeIntrinsics{525, 525, 319.5, 239.5};
        cloud = foothold::ReadCloud(file, options);
      } else {
        cloud = foothold::ReadCloud(file);
      }
    } catch (const std::exception& e) {
      std::cerr << "make_seeds: skipping " << file << ": " << e.what() << "\n";
      continue;
    }
    const std::string stem = "real_" + file.stem().string();
    WriteCloudSeeds(out, stem, Piece(cloud));
    // Neighborhoods of radius 5 cm about a few valid points, relative to their centre, for the
    // fit; the fitted patches (accepted or not) for the patch reader and the contact analysis.
    std::vector<Eigen::Vector3d> valid;
    for (const Eigen::Vector3f& p : cloud.points) {
      if (foothold::IsValidPoint(p)) valid.push_back(p.cast<double>());
    }
    if (valid.empty()) continue;
    foothold::PatchFile fitted;
    for (int s = 1; s <= 4; ++s) {
      const Eigen::Vector3d centre = valid[valid.size() * s / 5];
      std::vector<Eigen::Vector3d> near;
      for (std::size_t i = 0; i < valid.size() && near.size() < 128; i += 3) {
        if ((valid[i] - centre).norm() <= 0.05) near.push_back(valid[i] - centre);
      }
      const Eigen::Vector3d viewpoint = cloud.sensor_origin - centre;
      const std::string name = stem + "_" + std::to_string(s);
      Write(out / "fit" / (name + ".bin"), FitSeed(near, viewpoint, 0, 0));
      foothold::FitOptions options;
      options.viewpoint_W = viewpoint;
      const foothold::PatchFit fit = foothold::FitPatch(near, options);
      if (!fit.patch) continue;
      fitted.patches.push_back({*fit.patch, {{"accepted", fit.accepted()}}});
      Write(out / "contact" / (name + ".bin"), ContactSeed(*fit.patch, 1, 0.2, 0.1));
    }
    if (!fitted.patches.empty()) {
      Write(out / "patch_json" / (stem + ".json"), foothold::FormatPatches(fitted));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string mode = argc > 2 ? argv[1] : "";
    if (mode == "synthetic" && argc == 3) {
      Synthetic(argv[2]);
      return 0;
    }
    if (mode == "real" && argc >= 3) {
      Real(argv[2], std::vector<fs::path>(argv + 3, argv + argc));
      return 0;
    }
    std::cerr << "usage: make_seeds synthetic OUT_DIR | make_seeds real OUT_DIR CLOUD...\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "make_seeds: " << e.what() << "\n";
    return 1;
  }
}
