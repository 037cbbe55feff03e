#include "coupling/tied_problem.hpp"

#include <algorithm>
#include <tuple>
#include <map>
#include <set>

#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "coupling/mortar_integration.hpp"

namespace poroheart {
namespace {

// A master facet as every rank receives it: type, nodes (their first displacement dof: unique
// over the ranks), the nodes' pressure dofs and their coordinates.
constexpr int kPacked = 1 + 4 + 4 + 12;

bool linear_facet(CellType type) {
  return type == CellType::Line2 || type == CellType::Tri3 || type == CellType::Quad4;
}

void pack(const Mesh& mesh, const DofLayout& dofs, std::size_t k, std::vector<double>& out) {
  const auto f = mesh.facets.cell(k);
  out.push_back(static_cast<double>(static_cast<int>(mesh.facets.type)));
  for (std::size_t a = 0; a < 4; ++a) out.push_back(a < f.size() ? static_cast<double>(dofs.u_dof[f[a]]) : -1.0);
  for (std::size_t a = 0; a < 4; ++a) out.push_back(a < f.size() ? static_cast<double>(dofs.p_dof[f[a]]) : -1.0);
  for (std::size_t a = 0; a < 4; ++a)
    for (int j = 0; j < 3; ++j) out.push_back(a < f.size() ? mesh.X[f[a]][j] : 0.0);
}

MortarFacet unpack(const double* v, std::map<PetscInt, PetscInt>& p_of) {
  MortarFacet f;
  f.type = static_cast<CellType>(static_cast<int>(v[0]));
  for (int a = 0; a < f.size(); ++a) {
    f.node[a] = static_cast<std::int64_t>(v[1 + a]);
    p_of[static_cast<PetscInt>(v[1 + a])] = static_cast<PetscInt>(v[5 + a]);
    f.X[a] = Vec3(v[9 + 3 * a], v[10 + 3 * a], v[11 + 3 * a]);
  }
  return f;
}

std::vector<double> all_gather(const std::vector<double>& mine, MPI_Comm comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  int n = static_cast<int>(mine.size());
  std::vector<int> counts(ranks), offsets(ranks, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < ranks; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(offsets.back() + counts.back());
  MPI_Allgatherv(mine.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  return all;
}

// A sparse matrix over the layout from (row, column, value) triplets of owned rows, preallocated
// exactly.
Mat matrix_from(const DofLayout& dofs, const std::vector<std::tuple<PetscInt, PetscInt, double>>& entries) {
  std::vector<PetscInt> d_nnz(dofs.n_owned, 0), o_nnz(dofs.n_owned, 0);
  const PetscInt lo = dofs.first_owned, hi = dofs.first_owned + dofs.n_owned;
  for (const auto& [r, c, v] : entries) ++(c >= lo && c < hi ? d_nnz : o_nnz)[r - lo];
  Mat A = create_aij_matrix(dofs, d_nnz, o_nnz);
  for (const auto& [r, c, v] : entries) PH_PETSC(MatSetValue(A, r, c, v, ADD_VALUES));
  PH_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PH_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  return A;
}

}  // namespace

TiedProblem::TiedProblem(SolidProblem& solid, std::vector<TieInterface> ties)
    : solid_(solid), ties_(std::move(ties)) {
  const Mesh& mesh = solid.mesh();
  const DofLayout& dofs = solid.dofs();
  const MPI_Comm comm = dofs.comm;
  if (!linear_facet(mesh.facets.type))
    throw InputError("interfaces: '" + ties_.front().name + "': mortar tying needs linear facets (Line2, Tri3, " +
                     "Quad4: cells Tri3, Quad4, Tet4, Hex8); this mesh's cells are quadratic");

  // The node-level mortar integrals of every interface, in rows and columns of the nodes' first
  // displacement dof: D (a vector), M, and which slave nodes tie their pressure.
  PetscHandle<Vec> D, tie_p;
  PH_PETSC(VecCreateMPI(comm, dofs.n_owned, dofs.n_global, D.out()));
  PH_PETSC(VecDuplicate(D, tie_p.out()));
  PH_PETSC(VecZeroEntries(D));
  PH_PETSC(VecZeroEntries(tie_p));
  std::map<PetscInt, PetscInt> p_of;  // master node (first u dof) -> its pressure dof
  std::vector<std::tuple<PetscInt, PetscInt, double>> m_entries;
  std::set<PetscInt> master_nodes;
  for (const auto& tie : ties_) {
    std::vector<double> packed;
    std::vector<MortarFacet> slave;
    double size = 0.0;
    for (auto k : dofs.my_facets) {
      if (mesh.facets.tags[k] == tie.master_tag) pack(mesh, dofs, k, packed);
      if (mesh.facets.tags[k] != tie.slave_tag) continue;
      MortarFacet f;
      f.type = mesh.facets.type;
      const auto nodes = mesh.facets.cell(k);
      for (int a = 0; a < f.size(); ++a) {
        f.node[a] = dofs.u_dof[nodes[a]];
        f.X[a] = mesh.X[nodes[a]];
      }
      for (int a = 1; a < f.size(); ++a) size = std::max(size, (f.X[a] - f.X[0]).norm());
      slave.push_back(f);
    }
    MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_DOUBLE, MPI_MAX, comm);
    const std::vector<double> all = all_gather(packed, comm);
    std::vector<MortarFacet> master;
    for (std::size_t i = 0; i < all.size(); i += kPacked) master.push_back(unpack(&all[i], p_of));
    for (const auto& f : master)
      for (int a = 0; a < f.size(); ++a) master_nodes.insert(static_cast<PetscInt>(f.node[a]));
    // Facing facets of two meshes of one curved surface are apart by a fraction of a facet.
    const MortarMatrices mm = mortar_matrices(slave, master, 0.25 * size);
    double areas[2] = {mm.slave_area, mm.covered_area};
    MPI_Allreduce(MPI_IN_PLACE, areas, 2, MPI_DOUBLE, MPI_SUM, comm);
    if (master.empty() || !(areas[1] > 1e-6 * areas[0]))
      throw InputError("interfaces: '" + tie.name + "': the master surface '" + tie.master +
                       "' lies nowhere over the slave surface '" + tie.slave + "' (no projection found: the " +
                       "surfaces must face each other, within a quarter of a facet)");
    for (const auto& [node, d] : mm.D) {
      PH_PETSC(VecSetValue(D, static_cast<PetscInt>(node), d, ADD_VALUES));
      if (tie.pressure) PH_PETSC(VecSetValue(tie_p, static_cast<PetscInt>(node), 1.0, ADD_VALUES));
    }
    for (const auto& [jl, v] : mm.M)
      m_entries.emplace_back(static_cast<PetscInt>(jl.first), static_cast<PetscInt>(jl.second), v);
  }
  PH_PETSC(VecAssemblyBegin(D));
  PH_PETSC(VecAssemblyEnd(D));
  PH_PETSC(VecAssemblyBegin(tie_p));
  PH_PETSC(VecAssemblyEnd(tie_p));
  // M's rows go to their owners.
  PetscHandle<Mat> M;
  {
    Mat pre;
    PH_PETSC(MatCreate(comm, &pre));
    PH_PETSC(MatSetSizes(pre, dofs.n_owned, dofs.n_owned, dofs.n_global, dofs.n_global));
    PH_PETSC(MatSetType(pre, MATPREALLOCATOR));
    PH_PETSC(MatSetUp(pre));
    for (const auto& [r, c, v] : m_entries) PH_PETSC(MatSetValue(pre, r, c, 0.0, ADD_VALUES));
    PH_PETSC(MatAssemblyBegin(pre, MAT_FINAL_ASSEMBLY));
    PH_PETSC(MatAssemblyEnd(pre, MAT_FINAL_ASSEMBLY));
    PH_PETSC(MatCreate(comm, M.out()));
    PH_PETSC(MatSetSizes(M, dofs.n_owned, dofs.n_owned, dofs.n_global, dofs.n_global));
    PH_PETSC(MatSetType(M, MATAIJ));
    PH_PETSC(MatPreallocatorPreallocate(pre, PETSC_TRUE, M));
    PH_PETSC(MatDestroy(&pre));
    for (const auto& [r, c, v] : m_entries) PH_PETSC(MatSetValue(M, r, c, v, ADD_VALUES));
    PH_PETSC(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
    PH_PETSC(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
  }

  // The held (Dirichlet) master dofs, known to every rank.
  std::set<PetscInt> master_dofs;
  for (PetscInt n : master_nodes) {
    for (int k = 0; k < dofs.ncomp; ++k) master_dofs.insert(n + k);
    if (p_of[n] >= 0) master_dofs.insert(p_of[n]);
  }
  const std::vector<PetscInt>& held = solid.dirichlet_rows();
  std::vector<double> my_held;
  for (PetscInt r : held)
    if (master_dofs.count(r)) my_held.push_back(static_cast<double>(r));
  std::set<PetscInt> held_master;
  for (double r : all_gather(my_held, comm)) held_master.insert(static_cast<PetscInt>(r));
  auto is_held = [&](PetscInt row) { return std::binary_search(held.begin(), held.end(), row); };

  // The tied rows this rank owns: T, G = I - P and P, and 1 / D.
  std::vector<std::tuple<PetscInt, PetscInt, double>> t_entries, g_entries, p_entries;
  std::vector<std::pair<PetscInt, double>> d_inv;
  std::set<PetscInt> tied;
  const PetscScalar *d, *tp;
  PH_PETSC(VecGetArrayRead(D, &d));
  PH_PETSC(VecGetArrayRead(tie_p, &tp));
  double d_max = 0.0;
  for (PetscInt i = 0; i < dofs.n_owned; ++i) d_max = std::max(d_max, d[i]);
  MPI_Allreduce(MPI_IN_PLACE, &d_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  for (std::size_t n = 0; n < mesh.X.size(); ++n) {
    if (dofs.node_owner[n] != dofs.rank) continue;
    const PetscInt r = dofs.u_dof[n];
    const double Dj = d[r - dofs.first_owned];
    if (!(Dj > 1e-10 * d_max)) continue;  // not on a slave surface, or no master facet over it
    if (master_nodes.count(r))
      throw InputError("interfaces: the node at (" + std::to_string(mesh.X[n].x()) + ", " +
                       std::to_string(mesh.X[n].y()) + ", " + std::to_string(mesh.X[n].z()) +
                       ") is on a slave surface and on a master surface; a node may be tied only once");
    PetscInt ncols;
    const PetscInt* cols;
    const PetscScalar* vals;
    PH_PETSC(MatGetRow(M, r, &ncols, &cols, &vals));
    auto tie_row = [&](PetscInt row, auto&& master_col) {
      if (is_held(row)) return;
      tied.insert(row);
      g_entries.emplace_back(row, row, 1.0);
      d_inv.emplace_back(row, 1.0 / Dj);
      for (PetscInt c = 0; c < ncols; ++c) {
        const PetscInt col = master_col(cols[c]);
        const double P = vals[c] / Dj;
        g_entries.emplace_back(row, col, -P);
        p_entries.emplace_back(row, col, P);
        if (!held_master.count(col)) t_entries.emplace_back(row, col, P);
      }
    };
    for (int k = 0; k < dofs.ncomp; ++k) tie_row(r + k, [k](PetscInt c) { return c + k; });
    if (tp[r - dofs.first_owned] > 0.0 && dofs.p_dof[n] >= 0)
      tie_row(dofs.p_dof[n], [&](PetscInt c) { return p_of.at(c); });
    PH_PETSC(MatRestoreRow(M, r, &ncols, &cols, &vals));
  }
  PH_PETSC(VecRestoreArrayRead(tie_p, &tp));
  PH_PETSC(VecRestoreArrayRead(D, &d));
  for (PetscInt row = dofs.first_owned; row < dofs.first_owned + dofs.n_owned; ++row)
    if (!tied.count(row)) t_entries.emplace_back(row, row, 1.0);
  tied_rows_ = static_cast<long long>(tied.size());
  MPI_Allreduce(MPI_IN_PLACE, &tied_rows_, 1, MPI_LONG_LONG, MPI_SUM, comm);
  T_.reset(matrix_from(dofs, t_entries));
  G_.reset(matrix_from(dofs, g_entries));
  P_.reset(matrix_from(dofs, p_entries));
  D_inv_.reset(create_vector());
  PH_PETSC(VecZeroEntries(D_inv_));
  for (const auto& [row, v] : d_inv) PH_PETSC(VecSetValue(D_inv_, row, v, INSERT_VALUES));
  PH_PETSC(VecAssemblyBegin(D_inv_));
  PH_PETSC(VecAssemblyEnd(D_inv_));
  R_full_.reset(create_vector());
  work_.reset(create_vector());

  // The pattern of T^T J T + G, from the bodies' pattern.
  J_full_.reset(solid.create_matrix());
  solid.insert_pattern(J_full_);
  PH_PETSC(MatSetOption(J_full_, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));
  PH_PETSC(MatSetOption(J_full_, MAT_KEEP_NONZERO_PATTERN, PETSC_TRUE));
  PH_PETSC(MatPtAP(J_full_, T_, MAT_INITIAL_MATRIX, PETSC_DEFAULT, Q_.out()));
  PH_PETSC(MatDuplicate(Q_, MAT_COPY_VALUES, pattern_.out()));
  PH_PETSC(MatAXPY(pattern_, 1.0, G_, DIFFERENT_NONZERO_PATTERN));
}

Mat TiedProblem::create_matrix() const {
  Mat J;
  PH_PETSC(MatDuplicate(pattern_, MAT_DO_NOT_COPY_VALUES, &J));
  PH_PETSC(MatSetOption(J, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE));
  return J;
}

bool TiedProblem::residual(Vec U, double t, Vec R) {
  const bool admissible = solid_.residual(U, t, R_full_);
  PH_PETSC(MatMultTranspose(T_, R_full_, R));
  PH_PETSC(MatMultAdd(G_, U, R, R));
  return admissible;
}

void TiedProblem::jacobian(Vec U, double t, Mat J) {
  solid_.jacobian(U, t, J_full_);
  Mat Q = Q_;
  PH_PETSC(MatPtAP(J_full_, T_, MAT_REUSE_MATRIX, PETSC_DEFAULT, &Q));
  PH_PETSC(MatZeroEntries(J));
  PH_PETSC(MatAXPY(J, 1.0, Q_, SUBSET_NONZERO_PATTERN));
  PH_PETSC(MatAXPY(J, 1.0, G_, SUBSET_NONZERO_PATTERN));
}

void TiedProblem::apply_dirichlet(Vec U, double t) const {
  solid_.apply_dirichlet(U, t);
  // U_s = U_s - (G U)_s = (P U_m)_s in the tied rows; G U is zero elsewhere.
  PH_PETSC(MatMult(G_, U, work_));
  PH_PETSC(VecAXPY(U, -1.0, work_));
}

void TiedProblem::multipliers(Vec U, double t, Vec out) {
  solid_.raw_residual(U, t, R_full_);
  PH_PETSC(VecPointwiseMult(out, D_inv_, R_full_));
}

}  // namespace poroheart
