#pragma once
/// \file
/// Linear RGBA colours and the fixed palette of the renderer. Components are in [0, 1]; alpha < 1
/// makes an object translucent (drawn after all opaque objects, alpha-blended).

namespace conga::render {

struct Color {
  float r = 1.0f;
  float g = 1.0f;
  float b = 1.0f;
  float a = 1.0f;  ///< opacity: 1 opaque, 0 invisible

  /// The same colour with another opacity.
  [[nodiscard]] constexpr Color with_alpha(float alpha) const noexcept { return {r, g, b, alpha}; }
  [[nodiscard]] constexpr bool is_translucent() const noexcept { return a < 1.0f; }
};

/// The fixed palette. Robot colours follow the paper's figures: initial configurations white,
/// final grey (Fig. 3); individually solved green, cooperatively solved blue (Fig. 2); targets red.
namespace colors {
inline constexpr Color background{0.86f, 0.88f, 0.91f, 1.0f};
inline constexpr Color table{0.80f, 0.70f, 0.58f, 1.0f};
inline constexpr Color robot_initial{0.97f, 0.97f, 0.97f, 0.45f};     ///< white, translucent
inline constexpr Color robot_final{0.55f, 0.56f, 0.58f, 1.0f};        ///< grey
inline constexpr Color robot_individual{0.25f, 0.70f, 0.30f, 1.0f};   ///< green
inline constexpr Color robot_cooperative{0.20f, 0.40f, 0.85f, 1.0f};  ///< blue
inline constexpr Color robot_orange{0.95f, 0.55f, 0.15f, 1.0f};
inline constexpr Color point{0.85f, 0.10f, 0.10f, 1.0f};       ///< red target points
inline constexpr Color point_pair{0.80f, 0.15f, 0.70f, 1.0f};  ///< magenta
inline constexpr Color line{0.10f, 0.65f, 0.75f, 1.0f};        ///< teal
inline constexpr Color circle{0.90f, 0.45f, 0.05f, 1.0f};      ///< orange
inline constexpr Color plane{0.85f, 0.12f, 0.12f, 0.35f};      ///< translucent red (Fig. 2)
inline constexpr Color sphere{0.55f, 0.25f, 0.80f, 0.35f};     ///< translucent violet
inline constexpr Color axis_x{0.90f, 0.10f, 0.10f, 1.0f};
inline constexpr Color axis_y{0.10f, 0.75f, 0.10f, 1.0f};
inline constexpr Color axis_z{0.10f, 0.25f, 0.90f, 1.0f};
}  // namespace colors

}  // namespace conga::render
