#include "coupling/tied_problem.hpp"

#include <algorithm>
#include <tuple>
#include <map>
#include <set>

#include "core/collectively.hpp"
#include "core/errors.hpp"
#include "core/petsc_error.hpp"
#include "coupling/mortar_integration.hpp"

namespace poroheart {
namespace {

// A master facet as it travels to the ranks whose slave facets it may face: type, nodes (their
// first displacement dof: unique over the ranks), the nodes' pressure dofs, their coordinates and
// which of their dofs are held by Dirichlet conditions (bit k: component k, bit 3: the pressure).
constexpr int kPacked = 1 + 4 + 4 + 12 + 4;

bool linear_facet(CellType type) {
  return type == CellType::Line2 || type == CellType::Tri3 || type == CellType::Quad4;
}

// held(g): whether global dof g (of a node of my cells) is held.
template <class Held>
void pack(const Mesh& mesh, const DofLayout& dofs, std::size_t k, Held&& held, std::vector<double>& out) {
  const auto f = mesh.facets.cell(k);
  out.push_back(static_cast<double>(static_cast<int>(mesh.facets.type)));
  for (std::size_t a = 0; a < 4; ++a) out.push_back(a < f.size() ? static_cast<double>(dofs.u_dof[f[a]]) : -1.0);
  for (std::size_t a = 0; a < 4; ++a) out.push_back(a < f.size() ? static_cast<double>(dofs.p_dof[f[a]]) : -1.0);
  for (std::size_t a = 0; a < 4; ++a)
    for (int j = 0; j < 3; ++j) out.push_back(a < f.size() ? mesh.X[f[a]][j] : 0.0);
  for (std::size_t a = 0; a < 4; ++a) {
    int mask = 0;
    for (int c = 0; a < f.size() && c < dofs.ncomp; ++c) mask |= held(dofs.u_dof[f[a]] + c) ? 1 << c : 0;
    if (a < f.size() && dofs.p_dof[f[a]] >= 0 && held(dofs.p_dof[f[a]])) mask |= 1 << 3;
    out.push_back(mask);
  }
}

// Unpacks a master facet; records its nodes' pressure dofs and the held dofs among theirs.
MortarFacet unpack(const double* v, int ncomp, std::map<PetscInt, PetscInt>& p_of, std::set<PetscInt>& held) {
  MortarFacet f;
  f.type = static_cast<CellType>(static_cast<int>(v[0]));
  for (int a = 0; a < f.size(); ++a) {
    const auto u = static_cast<PetscInt>(v[1 + a]), p = static_cast<PetscInt>(v[5 + a]);
    f.node[a] = u;
    p_of[u] = p;
    f.X[a] = Vec3(v[9 + 3 * a], v[10 + 3 * a], v[11 + 3 * a]);
    const int mask = static_cast<int>(v[21 + a]);
    for (int c = 0; c < ncomp; ++c)
      if (mask & (1 << c)) held.insert(u + c);
    if (mask & (1 << 3)) held.insert(p);
  }
  return f;
}

// The master facets (packed) that may lie over another rank's slave facets go to that rank: each
// rank's box around its slave facets, grown by `gap`, is known to all. No rank holds a whole
// master surface, only the part over its own slave facets.
std::vector<double> send_to_slaves(const std::vector<double>& packed, const Vec3& lo, const Vec3& hi, double gap,
                                   MPI_Comm comm) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const double mine[6] = {lo.x() - gap, lo.y() - gap, lo.z() - gap, hi.x() + gap, hi.y() + gap, hi.z() + gap};
  std::vector<double> boxes(6 * static_cast<std::size_t>(ranks));
  MPI_Allgather(mine, 6, MPI_DOUBLE, boxes.data(), 6, MPI_DOUBLE, comm);
  std::vector<std::vector<double>> to(ranks);
  for (std::size_t i = 0; i < packed.size(); i += kPacked) {
    const int n = nodes_per_cell(static_cast<CellType>(static_cast<int>(packed[i])));
    Vec3 flo = Vec3::Constant(1e300), fhi = Vec3::Constant(-1e300);
    for (int a = 0; a < n; ++a) {
      const Vec3 x(packed[i + 9 + 3 * a], packed[i + 10 + 3 * a], packed[i + 11 + 3 * a]);
      flo = flo.cwiseMin(x), fhi = fhi.cwiseMax(x);
    }
    for (int r = 0; r < ranks; ++r) {
      const double* b = &boxes[6 * static_cast<std::size_t>(r)];
      if (flo.x() <= b[3] && fhi.x() >= b[0] && flo.y() <= b[4] && fhi.y() >= b[1] && flo.z() <= b[5] && fhi.z() >= b[2])
        to[r].insert(to[r].end(), packed.begin() + static_cast<std::ptrdiff_t>(i),
                     packed.begin() + static_cast<std::ptrdiff_t>(i + kPacked));
    }
  }
  std::vector<int> send_counts(ranks), recv_counts(ranks), send_at(ranks, 0), recv_at(ranks, 0);
  for (int r = 0; r < ranks; ++r) send_counts[r] = static_cast<int>(to[r].size());
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  std::vector<double> send;
  for (int r = 0; r < ranks; ++r) {
    send_at[r] = static_cast<int>(send.size());
    send.insert(send.end(), to[r].begin(), to[r].end());
  }
  for (int r = 1; r < ranks; ++r) recv_at[r] = recv_at[r - 1] + recv_counts[r - 1];
  std::vector<double> received(static_cast<std::size_t>(recv_at.back() + recv_counts.back()));
  MPI_Alltoallv(send.data(), send_counts.data(), send_at.data(), MPI_DOUBLE, received.data(), recv_counts.data(),
                recv_at.data(), MPI_DOUBLE, comm);
  return received;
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

// The same from triplets of any rows (summed into their owners' rows), preallocated by PETSc's
// MATPREALLOCATOR.
Mat summed(const DofLayout& dofs, const std::vector<std::tuple<PetscInt, PetscInt, double>>& entries) {
  Mat pre, A;
  PH_PETSC(MatCreate(dofs.comm, &pre));
  PH_PETSC(MatSetSizes(pre, dofs.n_owned, dofs.n_owned, dofs.n_global, dofs.n_global));
  PH_PETSC(MatSetType(pre, MATPREALLOCATOR));
  PH_PETSC(MatSetUp(pre));
  for (const auto& [r, c, v] : entries) PH_PETSC(MatSetValue(pre, r, c, 0.0, ADD_VALUES));
  PH_PETSC(MatAssemblyBegin(pre, MAT_FINAL_ASSEMBLY));
  PH_PETSC(MatAssemblyEnd(pre, MAT_FINAL_ASSEMBLY));
  PH_PETSC(MatCreate(dofs.comm, &A));
  PH_PETSC(MatSetSizes(A, dofs.n_owned, dofs.n_owned, dofs.n_global, dofs.n_global));
  PH_PETSC(MatSetType(A, MATAIJ));
  PH_PETSC(MatPreallocatorPreallocate(pre, PETSC_TRUE, A));
  PH_PETSC(MatDestroy(&pre));
  for (const auto& [r, c, v] : entries) PH_PETSC(MatSetValue(A, r, c, v, ADD_VALUES));
  PH_PETSC(MatAssemblyBegin(A, MAT_FINAL_ASSEMBLY));
  PH_PETSC(MatAssemblyEnd(A, MAT_FINAL_ASSEMBLY));
  return A;
}

}  // namespace

TiedProblem::TiedProblem(SolidProblem& solid, std::vector<TieInterface> ties)
    : SolidCoupling(solid), ties_(std::move(ties)) {
  const Mesh& mesh = solid.mesh();
  const DofLayout& dofs = solid.dofs();
  const MPI_Comm comm = dofs.comm;
  if (!linear_facet(mesh.facets.type))
    throw InputError("interfaces: '" + ties_.front().name + "': mortar tying needs linear facets (Line2, Tri3, " +
                     "Quad4: cells Tri3, Quad4, Tet4, Hex8); this mesh's cells are quadratic");

  // Which dofs are held (Dirichlet), at the nodes of my cells: packed with the master facets.
  PetscHandle<Vec> held_flags;
  PH_PETSC(VecCreateGhost(comm, dofs.n_owned, PETSC_DECIDE, static_cast<PetscInt>(dofs.ghosts.size()),
                          dofs.ghosts.data(), held_flags.out()));
  PH_PETSC(VecZeroEntries(held_flags));
  for (PetscInt r : solid.dirichlet_rows()) PH_PETSC(VecSetValue(held_flags, r, 1.0, INSERT_VALUES));
  PH_PETSC(VecAssemblyBegin(held_flags));
  PH_PETSC(VecAssemblyEnd(held_flags));
  PH_PETSC(VecGhostUpdateBegin(held_flags, INSERT_VALUES, SCATTER_FORWARD));
  PH_PETSC(VecGhostUpdateEnd(held_flags, INSERT_VALUES, SCATTER_FORWARD));
  Vec held_local;
  const PetscScalar* hf;
  PH_PETSC(VecGhostGetLocalForm(held_flags, &held_local));
  PH_PETSC(VecGetArrayRead(held_local, &hf));
  auto held_here = [&](PetscInt g) { return hf[dofs.local(g)] > 0.0; };

  // The mortar integrals of every interface, in the rows of the tied slave dofs (each component of
  // a slave node, and its pressure where p is tied) and the columns of the master dofs: D (a
  // vector), M, and M without the held master columns (for T). Each rank integrates the slave
  // facets of its cells; the sums go to the rows' owners.
  PetscHandle<Vec> D;
  PH_PETSC(VecCreateMPI(comm, dofs.n_owned, dofs.n_global, D.out()));
  PH_PETSC(VecZeroEntries(D));
  std::vector<std::tuple<PetscInt, PetscInt, double>> m_all, m_free;
  std::set<PetscInt> master_nodes, slave_nodes;
  for (const auto& tie : ties_) {
    std::vector<double> packed;
    std::vector<MortarFacet> slave;
    std::map<PetscInt, PetscInt> slave_p;  // slave node (first u dof) -> its pressure dof
    double size = 0.0;
    Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
    for (auto k : dofs.my_facets) {
      if (mesh.facets.tags[k] == tie.master_tag) pack(mesh, dofs, k, held_here, packed);
      if (mesh.facets.tags[k] != tie.slave_tag) continue;
      MortarFacet f;
      f.type = mesh.facets.type;
      const auto nodes = mesh.facets.cell(k);
      for (int a = 0; a < f.size(); ++a) {
        f.node[a] = dofs.u_dof[nodes[a]];
        f.X[a] = mesh.X[nodes[a]];
        slave_p[dofs.u_dof[nodes[a]]] = dofs.p_dof[nodes[a]];
        lo = lo.cwiseMin(f.X[a]), hi = hi.cwiseMax(f.X[a]);
      }
      for (int a = 1; a < f.size(); ++a) size = std::max(size, (f.X[a] - f.X[0]).norm());
      slave.push_back(f);
    }
    MPI_Allreduce(MPI_IN_PLACE, &size, 1, MPI_DOUBLE, MPI_MAX, comm);
    // Facing facets of two meshes of one curved surface are apart by a fraction of a facet.
    const double gap = 0.25 * size;
    const std::vector<double> near = send_to_slaves(packed, lo, hi, gap, comm);
    std::vector<MortarFacet> master;
    std::map<PetscInt, PetscInt> p_of;  // master node (first u dof) -> its pressure dof
    std::set<PetscInt> held_master;     // the held dofs of those master nodes
    for (std::size_t i = 0; i < near.size(); i += kPacked)
      master.push_back(unpack(&near[i], dofs.ncomp, p_of, held_master));
    for (const auto& [u, p] : p_of) master_nodes.insert(u);
    const MortarMatrices mm = mortar_matrices(slave, master, gap);
    double areas[2] = {mm.slave_area, mm.covered_area};
    MPI_Allreduce(MPI_IN_PLACE, areas, 2, MPI_DOUBLE, MPI_SUM, comm);
    if (!(areas[1] > 1e-6 * areas[0]))
      throw InputError("interfaces: '" + tie.name + "': the master surface '" + tie.master +
                       "' lies nowhere over the slave surface '" + tie.slave + "' (no projection found: the " +
                       "surfaces must face each other, within a quarter of a facet)");
    for (const auto& [node, d] : mm.D) {
      const auto j = static_cast<PetscInt>(node);
      slave_nodes.insert(j);
      for (int c = 0; c < dofs.ncomp; ++c) PH_PETSC(VecSetValue(D, j + c, d, ADD_VALUES));
      if (tie.pressure && slave_p.at(j) >= 0) PH_PETSC(VecSetValue(D, slave_p.at(j), d, ADD_VALUES));
    }
    auto add = [&](PetscInt row, PetscInt col, double v) {
      m_all.emplace_back(row, col, v);
      if (!held_master.count(col)) m_free.emplace_back(row, col, v);
    };
    for (const auto& [jl, v] : mm.M) {
      const auto j = static_cast<PetscInt>(jl.first), l = static_cast<PetscInt>(jl.second);
      for (int c = 0; c < dofs.ncomp; ++c) add(j + c, l + c, v);
      if (tie.pressure && slave_p.at(j) >= 0 && p_of.at(l) >= 0) add(slave_p.at(j), p_of.at(l), v);
    }
  }
  PH_PETSC(VecRestoreArrayRead(held_local, &hf));
  PH_PETSC(VecGhostRestoreLocalForm(held_flags, &held_local));
  collectively(comm, [&] {
    for (PetscInt j : slave_nodes)
      if (master_nodes.count(j))
        throw InputError("interfaces: a node is on a slave surface and on a master surface (its first dof " +
                         std::to_string(j) + "); a node may be tied only once");
  });
  PH_PETSC(VecAssemblyBegin(D));
  PH_PETSC(VecAssemblyEnd(D));
  const PetscHandle<Mat> M_all(summed(dofs, m_all)), M_free(summed(dofs, m_free));

  // The tied rows this rank owns: T (the kept master columns), G = I - P, and 1 / D. A held
  // slave dof is not tied; a dof with (almost) no master side over it neither.
  const std::vector<PetscInt>& held = solid.dirichlet_rows();
  std::vector<std::tuple<PetscInt, PetscInt, double>> t_entries, g_entries;
  std::vector<std::pair<PetscInt, double>> d_inv;
  std::set<PetscInt> tied;
  const PetscScalar* d;
  PH_PETSC(VecGetArrayRead(D, &d));
  double d_max = 0.0;
  for (PetscInt i = 0; i < dofs.n_owned; ++i) d_max = std::max(d_max, d[i]);
  MPI_Allreduce(MPI_IN_PLACE, &d_max, 1, MPI_DOUBLE, MPI_MAX, comm);
  auto row_of = [](Mat A, PetscInt row, double scale, auto&& use) {
    PetscInt ncols;
    const PetscInt* cols;
    const PetscScalar* vals;
    PH_PETSC(MatGetRow(A, row, &ncols, &cols, &vals));
    for (PetscInt c = 0; c < ncols; ++c) use(cols[c], vals[c] * scale);
    PH_PETSC(MatRestoreRow(A, row, &ncols, &cols, &vals));
  };
  for (PetscInt row = dofs.first_owned; row < dofs.first_owned + dofs.n_owned; ++row) {
    const double Dj = d[row - dofs.first_owned];
    if (!(Dj > 1e-10 * d_max) || std::binary_search(held.begin(), held.end(), row)) continue;
    tied.insert(row);
    d_inv.emplace_back(row, 1.0 / Dj);
    g_entries.emplace_back(row, row, 1.0);
    row_of(M_all, row, 1.0 / Dj, [&](PetscInt col, double P) { g_entries.emplace_back(row, col, -P); });
    row_of(M_free, row, 1.0 / Dj, [&](PetscInt col, double P) { t_entries.emplace_back(row, col, P); });
  }
  PH_PETSC(VecRestoreArrayRead(D, &d));
  for (PetscInt row = dofs.first_owned; row < dofs.first_owned + dofs.n_owned; ++row)
    if (!tied.count(row)) t_entries.emplace_back(row, row, 1.0);
  tied_rows_ = static_cast<long long>(tied.size());
  MPI_Allreduce(MPI_IN_PLACE, &tied_rows_, 1, MPI_LONG_LONG, MPI_SUM, comm);
  T_.reset(matrix_from(dofs, t_entries));
  G_.reset(matrix_from(dofs, g_entries));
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
