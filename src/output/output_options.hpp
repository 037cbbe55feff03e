#pragma once
#include <filesystem>
#include <set>
#include <string>

#include "io/vtu_writer.hpp"

namespace poroheart {

struct OutputOptions {
  std::filesystem::path directory;
  int every = 1;                 // output every N accepted steps (the last step always)
  std::set<std::string> fields;  // of: displacement, pressure, J, cauchy_stress, fibers, region,
                                 // porosity, fluid_content, darcy_flux (perfusion)
  bool vtu = true;
  io::Compression compression = io::Compression::ZLib;
};

}  // namespace poroheart
