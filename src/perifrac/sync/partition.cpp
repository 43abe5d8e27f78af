// partition_points (partition.hpp): Zoltan's RCB over the ranks' slices of the points.
#include "perifrac/sync/partition.hpp"

#include <stdexcept>
#include <string>

#ifdef PERIFRAC_MPI
#include <mpi.h>
#include <zoltan.h>
#endif

namespace perifrac {

#ifdef PERIFRAC_MPI

namespace {

// What Zoltan's callbacks read: this rank's slice [begin, end) of the points (by index).
template <int D>
struct Slice {
  const PointStore<D>* points;
  const BondFamilies* bonds;
  std::size_t begin, end;
};

template <int D>
int slice_size(void* data, int* error) {
  const auto* slice = static_cast<Slice<D>*>(data);
  *error = ZOLTAN_OK;
  return static_cast<int>(slice->end - slice->begin);
}

template <int D>
void slice_objects(void* data, int, int, ZOLTAN_ID_PTR global_ids, ZOLTAN_ID_PTR local_ids, int,
                   float* weights, int* error) {
  const auto* slice = static_cast<Slice<D>*>(data);
  for (std::size_t i = slice->begin; i < slice->end; ++i) {
    const std::size_t k = i - slice->begin;
    global_ids[k] = static_cast<ZOLTAN_ID_TYPE>(i);
    local_ids[k] = static_cast<ZOLTAN_ID_TYPE>(k);
    // One for the point's own work, one for each bond half it sweeps twice a step.
    weights[k] = 1.0f + static_cast<float>(slice->bonds->offset[i + 1] - slice->bonds->offset[i]);
  }
  *error = ZOLTAN_OK;
}

template <int D>
int dimensions(void*, int* error) {
  *error = ZOLTAN_OK;
  return D;
}

template <int D>
void slice_coordinates(void* data, int, int, int count, ZOLTAN_ID_PTR global_ids, ZOLTAN_ID_PTR, int,
                       double* xyz, int* error) {
  const auto* slice = static_cast<Slice<D>*>(data);
  for (int k = 0; k < count; ++k)
    for (int d = 0; d < D; ++d) xyz[D * k + d] = slice->points->reference[global_ids[k]][d];
  *error = ZOLTAN_OK;
}

void check(int code, const char* what) {
  if (code != ZOLTAN_OK) throw std::runtime_error(std::string("Zoltan: ") + what + " failed");
}

}  // namespace

template <int D>
std::vector<int> partition_points(const PointStore<D>& points, const BondFamilies& bonds,
                                  const Communicator& comm) {
  const std::size_t n = points.owned;
  if (!comm.distributed()) return std::vector<int>(points.size(), 0);
  std::vector<int> owner(points.size(), -1);  // mirror images [owned, size()): nobody's
  float version = 0;
  int argc = 0;
  check(Zoltan_Initialize(argc, nullptr, &version), "initialisation");
  Zoltan_Struct* zoltan = Zoltan_Create(*static_cast<MPI_Comm*>(comm.native()));
  Zoltan_Set_Param(zoltan, "DEBUG_LEVEL", "0");  // first: LB_METHOD prints at the default level
  Zoltan_Set_Param(zoltan, "LB_METHOD", "RCB");
  Zoltan_Set_Param(zoltan, "NUM_GID_ENTRIES", "1");
  Zoltan_Set_Param(zoltan, "NUM_LID_ENTRIES", "1");
  Zoltan_Set_Param(zoltan, "OBJ_WEIGHT_DIM", "1");
  Zoltan_Set_Param(zoltan, "RETURN_LISTS", "PARTS");  // the part of each of this rank's objects
  Zoltan_Set_Param(zoltan, "IMBALANCE_TOL", "1.02");
  const auto r = static_cast<std::size_t>(comm.rank()), p = static_cast<std::size_t>(comm.size());
  Slice<D> slice{&points, &bonds, n * r / p, n * (r + 1) / p};
  Zoltan_Set_Num_Obj_Fn(zoltan, slice_size<D>, &slice);
  Zoltan_Set_Obj_List_Fn(zoltan, slice_objects<D>, &slice);
  Zoltan_Set_Num_Geom_Fn(zoltan, dimensions<D>, &slice);
  Zoltan_Set_Geom_Multi_Fn(zoltan, slice_coordinates<D>, &slice);

  int changes = 0, gid_entries = 0, lid_entries = 0, imports = 0, exports = 0;
  ZOLTAN_ID_PTR import_gids = nullptr, import_lids = nullptr, export_gids = nullptr, export_lids = nullptr;
  int *import_procs = nullptr, *import_parts = nullptr, *export_procs = nullptr, *export_parts = nullptr;
  check(Zoltan_LB_Partition(zoltan, &changes, &gid_entries, &lid_entries, &imports, &import_gids,
                            &import_lids, &import_procs, &import_parts, &exports, &export_gids,
                            &export_lids, &export_procs, &export_parts),
        "RCB partition");
  // RETURN_LISTS PARTS: the export list holds every object of the slice with its part.
  std::vector<std::int64_t> mine(slice.end - slice.begin, comm.rank());
  for (int k = 0; k < exports; ++k) mine[export_lids[k]] = export_parts[k];
  Zoltan_LB_Free_Part(&import_gids, &import_lids, &import_procs, &import_parts);
  Zoltan_LB_Free_Part(&export_gids, &export_lids, &export_procs, &export_parts);
  Zoltan_Destroy(&zoltan);
  const std::vector<std::int64_t> all = comm.all_gather(mine);  // slices in rank order: index order
  for (std::size_t i = 0; i < n; ++i) owner[i] = static_cast<int>(all[i]);
  return owner;
}

#else

template <int D>
std::vector<int> partition_points(const PointStore<D>& points, const BondFamilies&, const Communicator&) {
  return std::vector<int>(points.size(), 0);
}

#endif

template std::vector<int> partition_points<2>(const PointStore<2>&, const BondFamilies&, const Communicator&);
template std::vector<int> partition_points<3>(const PointStore<3>&, const BondFamilies&, const Communicator&);

}  // namespace perifrac
