// fibers: {dti: F.nii.gz, kind: tensor | vector, fa: F_FA.nii.gz, fa_min, interpolation, components,
// transform}: a NIfTI image of diffusion tensors or principal eigenvectors (fibers/dti_import.hpp).
#include "fibers/dti_import.hpp"
#include "fibers/sources/register.hpp"

namespace poroheart {
namespace {

class DtiImage : public FiberSource {
 public:
  DtiImage(const Params& p, const ConfigNode* block) : block_(*block) {
    const ConfigNode& node = *block;
    o_.image = node.existing_file("dti");
    o_.kind = node.choice("kind", std::string("tensor"), {"tensor", "vector"}) == "tensor" ? DtiOptions::Tensor
                                                                                         : DtiOptions::Vector;
    if (node.has("fa")) o_.fa = node.existing_file("fa");
    o_.fa_min = p["fa_min"];
    o_.interpolation =
        node.choice("interpolation", std::string("log_euclidean"), {"log_euclidean", "nearest"}) == "nearest"
            ? DtiOptions::Nearest
            : DtiOptions::LogEuclidean;
    o_.components = node.choice("components", std::string("world"), {"world", "voxel"}) == "voxel"
                        ? DtiOptions::VoxelAxes
                        : DtiOptions::WorldAxes;
    if (node.has("transform")) {  // image world (mm) -> mesh (mm), 4x4 row-major
      const auto t = node.child("transform").as_numbers(16);
      for (int i = 0; i < 16; ++i) o_.transform(i / 4, i % 4) = t[static_cast<std::size_t>(i)];
    }
  }
  FiberField build(const Mesh& mesh, MPI_Comm comm) const override {
    return import_at(block_, [&] { return fibers_from_dti(mesh, o_, comm); });
  }

 private:
  ConfigNode block_;
  DtiOptions o_;
};

}  // namespace

void register_dti_image(Registry<FiberSource>& r) {
  r.add<DtiImage>("dti", "NIfTI image of diffusion tensors or principal eigenvectors (key: dti)",
                  {{"fa_min", "", 0.0, Range::closed(0.0, 1.0), "voxels of lower FA are filled from neighbours"}},
                  {{"dti", "the tensor or vector image (.nii, .nii.gz)"},
                   {"kind", "tensor (default) | vector"},
                   {"fa", "optional FA image on the same grid"},
                   {"interpolation", "log_euclidean (default) | nearest"},
                   {"components", "world (default) | voxel: the axes the image's components refer to"},
                   {"transform", "4x4 row-major matrix from image world (mm) to mesh (mm)"}});
}

}  // namespace poroheart
