#include "sim/runtime/mujoco_model.hpp"

#include <cstring>
#include <mutex>

#include "common/error.hpp"

namespace icub::sim {
namespace {

std::mutex warning_mutex;
std::function<void(const std::string&)> warning_callback;

// Throwing through MuJoCo's C frames is safe on x86-64 Linux: gcc emits unwind tables for C code
// by default, and MuJoCo holds no locks across mju_error.
void throw_mujoco_error(const char* message) {
  throw Error(std::string("MuJoCo: ") + message);
}

void forward_mujoco_warning(const char* message) {
  std::lock_guard lock(warning_mutex);
  if (warning_callback) warning_callback(std::string("MuJoCo: ") + message);
}

}  // namespace

void install_mujoco_error_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = throw_mujoco_error;
    mju_user_warning = forward_mujoco_warning;
  });
}

void set_mujoco_warning_callback(std::function<void(const std::string&)> callback) {
  install_mujoco_error_handlers();
  std::lock_guard lock(warning_mutex);
  warning_callback = std::move(callback);
}

VirtualFiles::VirtualFiles() : vfs_(std::make_unique<mjVFS>()) {
  mj_defaultVFS(vfs_.get());
}

VirtualFiles::~VirtualFiles() {
  mj_deleteVFS(vfs_.get());
}

void VirtualFiles::add(const std::string& name, std::string_view bytes) {
  install_mujoco_error_handlers();
  if (name.size() >= mjMAXVFSNAME) throw Error("virtual file name too long: " + name);
  const int status = mj_makeEmptyFileVFS(vfs_.get(), name.c_str(), static_cast<int>(bytes.size()));
  if (status == 1) throw Error("MuJoCo virtual file system is full, cannot add " + name);
  if (status == 2) throw Error("virtual file added twice: " + name);
  const int index = mj_findFileVFS(vfs_.get(), name.c_str());
  std::memcpy(vfs_->filedata[index], bytes.data(), bytes.size());
}

bool VirtualFiles::contains(const std::string& name) const {
  return mj_findFileVFS(vfs_.get(), name.c_str()) >= 0;
}

ModelPtr compile_model(const VirtualFiles& files, const std::string& main_file) {
  install_mujoco_error_handlers();
  if (!files.contains(main_file)) throw Error("no such virtual file: " + main_file);
  char error[1024] = "";
  ModelPtr model(mj_loadXML(main_file.c_str(), files.get(), error, sizeof error));
  if (!model) throw Error(std::string("MuJoCo rejected the model: ") + error).file(main_file);
  return model;
}

ModelPtr compile_model_text(std::string_view mjcf_text) {
  VirtualFiles files;
  files.add("model.xml", mjcf_text);
  return compile_model(files, "model.xml");
}

DataPtr make_data(const mjModel& model) {
  install_mujoco_error_handlers();
  DataPtr data(mj_makeData(&model));
  if (!data) throw Error("mj_makeData failed (out of memory?)");
  return data;
}

}  // namespace icub::sim
