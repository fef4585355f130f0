#pragma once

namespace pivot::app::keys {

// Key indices into ImGuiIO::KeysDown: GLFW's key codes, which the GLFW back end uses and the
// headless script driver uses too, so shortcuts read the same keys in both.
inline constexpr int kSpace = 32, kA = 65, kC = 67, kD = 68, kE = 69, kF = 70, kO = 79, kQ = 81,
                     kS = 83, kV = 86, kX = 88, kY = 89, kZ = 90;
inline constexpr int kEscape = 256, kEnter = 257, kTab = 258, kBackspace = 259, kInsert = 260,
                     kDelete = 261, kRight = 262, kLeft = 263, kDown = 264, kUp = 265,
                     kPageUp = 266, kPageDown = 267, kHome = 268, kEnd = 269, kF1 = 290;
inline constexpr int kLeftShift = 340, kLeftControl = 341, kLeftAlt = 342, kLeftSuper = 343,
                     kRightShift = 344, kRightControl = 345, kRightAlt = 346, kRightSuper = 347;

}  // namespace pivot::app::keys
