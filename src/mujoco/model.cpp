#include "conga/mujoco/model.hpp"

#include <cstring>
#include <new>

namespace conga::mujoco {

Model Model::from_xml(std::string_view mjcf) {
  // mjVFS holds fixed arrays for 2000 files (about 2 MB): on the heap, not the stack.
  // MuJoCo's virtual file system stops the process (mju_error) on an empty file: refuse it here.
  if (mjcf.empty()) throw CompileError("empty MJCF text");
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  constexpr const char* file = "conga_scene.xml";
  const int size = static_cast<int>(mjcf.size());
  if (mj_makeEmptyFileVFS(vfs.get(), file, size) != 0) {
    mj_deleteVFS(vfs.get());
    throw CompileError("the MJCF text could not be placed in MuJoCo's virtual file system");
  }
  const int index = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[index], mjcf.data(), mjcf.size());
  char error[1024] = "";
  mjModel* m = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (m == nullptr) throw CompileError(error[0] != '\0' ? error : "no message from MuJoCo");
  mjData* d = mj_makeData(m);
  if (d == nullptr) {
    mj_deleteModel(m);
    throw std::bad_alloc();
  }
  return Model(m, d);
}

int Model::id(mjtObj type, std::string_view name) const {
  const std::string text(name);
  const int i = mj_name2id(model_.get(), type, text.c_str());
  if (i < 0)
    throw std::invalid_argument("conga::mujoco::Model: no object named '" + text + "' of type " +
                                std::to_string(static_cast<int>(type)));
  return i;
}

}  // namespace conga::mujoco
