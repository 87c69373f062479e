#pragma once
// Owners of MuJoCo's model and data without MuJoCo's headers: what a class holds when only
// the adapter (mujoco_adapter.h) looks inside. mjModel and mjData are MuJoCo's typedefs of
// these structs (mjmodel.h, mjdata.h).

#include <memory>

struct mjModel_;
struct mjData_;

namespace mrms {

struct MjModelDeleter {
  void operator()(mjModel_* m) const;  // mj_deleteModel
};
struct MjDataDeleter {
  void operator()(mjData_* d) const;  // mj_deleteData
};
using MjModelPtr = std::unique_ptr<mjModel_, MjModelDeleter>;
using MjDataPtr = std::unique_ptr<mjData_, MjDataDeleter>;

}  // namespace mrms
