#pragma once
// Fiber frames at the mesh nodes from a diffusion tensor MRI (DTI) volume in NIfTI format
// (.nii or .nii.gz), e.g. the output of FSL dtifit:
//   Tensor: 6 values per voxel (4D image with 6 volumes, or 6 vector components), FSL dtifit
//           `_tensor` order Dxx, Dxy, Dxz, Dyy, Dyz, Dzz. Fiber f = principal eigenvector,
//           sheet s = second eigenvector (the sheet normal has the least diffusion; Scollan et
//           al. 1998, doi:10.1152/ajpheart.1998.275.6.H2308; Helm et al. 2005).
//   Vector: 3 values per voxel, the principal eigenvector (FSL `_V1`); the sheet is then some
//           direction orthogonal to f.
//
// Geometry. A voxel's world (scanner) position comes from the NIfTI sform when the file has
// one, else from the qform, else x = pixdim * index (NIfTI-1 header documentation, "methods
// 1-3", https://nifti.nimh.nih.gov/nifti-1/documentation/nifti1fields). `transform` maps that
// image world frame to the mesh frame (mm); a mesh node X is looked up at
// world = transform^-1 X. Fiber directions are mapped to the mesh by the linear part of
// `transform` (and made orthonormal again).
//
// Interpolation. LogEuclidean (tensors): the matrix logarithms of the 8 voxels around the point
// are averaged with trilinear weights and the result exponentiated (Arsigny et al. 2006,
// doi:10.1002/mrm.20965); invalid voxels are left out and the weights renormalised. For vector
// images LogEuclidean means trilinear interpolation of the vectors after aligning their signs
// with the heaviest neighbour's (fibers are axial: v and -v are the same fiber). Nearest: the
// voxel containing the point.
//
// Invalid points: outside the image (beyond the outer voxels' faces), or whose voxels all have
// FA < fa_min, zero, NaN/inf or non-positive-definite data. They are filled from the valid nodes
// around them (averaging over mesh edges, signs aligned) and counted in FiberField::filled.
// Afterwards f and s are made sign-consistent between neighbouring nodes (breadth-first over the
// node graph), so that interpolating node frames inside a cell does not cancel opposite signs.
//
// Every problem is an InputError naming the image file: missing file, not a NIfTI file, wrong
// number of components, FA image on another grid, no node with valid data (the message gives
// the mesh's and the image's bounding boxes).
#include <mpi.h>

#include <Eigen/Dense>
#include <filesystem>

#include "fibers/fiber_field.hpp"
#include "mesh/mesh.hpp"

namespace poroheart {

struct DtiOptions {
  std::filesystem::path image;  // the tensor or vector image (.nii / .nii.gz)
  enum Kind { Tensor, Vector } kind = Tensor;
  std::filesystem::path fa;  // optional FA image on the same grid (FSL `_FA`)
  double fa_min = 0.0;       // voxels with FA below this are invalid (masked)
  enum Interp { LogEuclidean, Nearest } interpolation = LogEuclidean;
  Eigen::Matrix4d transform = Eigen::Matrix4d::Identity();  // image world (mm) -> mesh (mm)
  // Axes the tensor / vector components refer to. WorldAxes: the image's world (sform/qform)
  // axes (MRtrix convention, and tools/make_synthetic_dti.py). VoxelAxes: FSL's convention,
  // the voxel axes i, j, k of the file, with the i component negated when the voxel-to-world
  // matrix has a positive determinant (FSL FAQ on bvecs; dtifit outputs follow the bvecs).
  enum Components { WorldAxes, VoxelAxes } components = WorldAxes;
};

// Frames at the nodes of this part of the mesh; nodes without valid data are filled from their
// neighbours across ranks. Collective over comm (one rank: MPI_COMM_SELF).
FiberField fibers_from_dti(const Mesh& mesh, const DtiOptions& opt, MPI_Comm comm = MPI_COMM_SELF);

}  // namespace poroheart
