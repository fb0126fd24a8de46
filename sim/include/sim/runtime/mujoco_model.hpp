// Compiling MuJoCo models from memory, with MuJoCo's errors turned into icub::Error.
//
// MuJoCo 2.2.2 calls exit() on a fatal error unless `mju_user_error` is set.
// `install_mujoco_error_handlers()` routes errors into a thrown icub::Error and warnings into a
// callback (default: dropped, the CLI installs a logger). It is idempotent and called by every
// entry point of this file, so a bad model is an error message, never a dead process.
//
//   icub::sim::VirtualFiles files;
//   files.add("scene.xml", mjcf_text);
//   files.add("wood.png", png_bytes);
//   icub::sim::ModelPtr model = icub::sim::compile_model(files, "scene.xml");
#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>
#include <string_view>

namespace icub::sim {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

void install_mujoco_error_handlers();
void set_mujoco_warning_callback(std::function<void(const std::string&)> callback);

// A MuJoCo virtual file system owned on the heap (an mjVFS is about 2 MB, too large for a stack).
class VirtualFiles {
 public:
  VirtualFiles();
  ~VirtualFiles();
  VirtualFiles(const VirtualFiles&) = delete;
  VirtualFiles& operator=(const VirtualFiles&) = delete;

  // Adds a file by name (no directories; MuJoCo strips paths). Throws on a repeated name or a full
  // file system.
  void add(const std::string& name, std::string_view bytes);
  bool contains(const std::string& name) const;
  const mjVFS* get() const { return vfs_.get(); }

 private:
  std::unique_ptr<mjVFS> vfs_;
};

// Compiles `main_file` (an MJCF in `files`). Throws icub::Error with MuJoCo's message on failure.
ModelPtr compile_model(const VirtualFiles& files, const std::string& main_file);
// Convenience: a single MJCF text with no assets.
ModelPtr compile_model_text(std::string_view mjcf_text);
DataPtr make_data(const mjModel& model);

}  // namespace icub::sim
