// fibers: {lon: F.lon}: an openCARP .lon file, fiber (and sheet) vectors per cell
// (fibers/vector_import.hpp).
#include "fibers/sources/register.hpp"
#include "fibers/vector_import.hpp"

namespace poroheart {
namespace {

class LonVectors : public FiberSource {
 public:
  LonVectors(const Params&, const ConfigNode* block) : block_(*block), file_(block->existing_file("lon")) {}
  FiberField build(const Mesh& mesh, MPI_Comm) const override {
    return import_at(block_, [&] { return fibers_from_lon(mesh, file_); });
  }

 private:
  ConfigNode block_;
  std::filesystem::path file_;
};

}  // namespace

void register_lon_vectors(Registry<FiberSource>& r) {
  r.add<LonVectors>("lon", "openCARP .lon file, one fiber (and sheet) vector per cell (key: lon)", {},
                    {{"lon", "the .lon file"}});
}

}  // namespace poroheart
