#pragma once
/// A compiled MuJoCo model with one mjData, owned together (RAII), built from MJCF text held in
/// memory. A model that fails to compile throws CompileError carrying MuJoCo's own error text.
#include <mujoco/mujoco.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace conga::mujoco {

/// MuJoCo rejected the model; what() is "conga::mujoco: the model does not compile: " followed
/// by MuJoCo's message (which names the element and, for XML errors, the line).
class CompileError : public std::runtime_error {
 public:
  explicit CompileError(const std::string& mujoco_message)
      : std::runtime_error("conga::mujoco: the model does not compile: " + mujoco_message),
        mujoco_message_(mujoco_message) {}
  /// MuJoCo's text alone.
  [[nodiscard]] const std::string& mujoco_message() const noexcept { return mujoco_message_; }

 private:
  std::string mujoco_message_;
};

class Model {
 public:
  /// Compiles MJCF text (no file is read: the text goes through MuJoCo's virtual file system).
  /// Throws CompileError with MuJoCo's message, std::bad_alloc if mjData cannot be allocated.
  [[nodiscard]] static Model from_xml(std::string_view mjcf);

  [[nodiscard]] const mjModel* model() const noexcept { return model_.get(); }
  [[nodiscard]] mjModel* model() noexcept { return model_.get(); }
  [[nodiscard]] const mjData* data() const noexcept { return data_.get(); }
  [[nodiscard]] mjData* data() noexcept { return data_.get(); }

  /// The id of a named object (mjOBJ_BODY, mjOBJ_JOINT, mjOBJ_ACTUATOR, …); throws
  /// std::invalid_argument naming it when the model has none.
  [[nodiscard]] int id(mjtObj type, std::string_view name) const;

 private:
  struct ModelDeleter {
    void operator()(mjModel* m) const noexcept { mj_deleteModel(m); }
  };
  struct DataDeleter {
    void operator()(mjData* d) const noexcept { mj_deleteData(d); }
  };
  Model(mjModel* m, mjData* d) : model_(m), data_(d) {}
  std::unique_ptr<mjModel, ModelDeleter> model_;
  std::unique_ptr<mjData, DataDeleter> data_;
};

}  // namespace conga::mujoco
