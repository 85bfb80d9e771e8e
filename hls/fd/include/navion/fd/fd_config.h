// Sizes of the FD tops. The chip's maximum configuration: the candidate
// list of a 752 x 480 frame on a 7 x 5 grid, 52 candidates per cell
// (1,820), and the selection and refinement of up to 200 features. The
// co-simulation size: 64 x 48, 4 x 2 cells of 8 candidates, 16 features.
// The score top (fd_score) runs on one 752 x 480 frame.
#pragma once

namespace navion::tops {
inline constexpr int kFdRows = 480;
inline constexpr int kFdCols = 752;
inline constexpr int kFdGridCols = 7;
inline constexpr int kFdGridRows = 5;
inline constexpr int kFdPerCell = 52;                                         // 1824 / 35
inline constexpr int kFdCells = kFdGridCols * kFdGridRows;                    // 35
inline constexpr int kFdCandidates = kFdGridCols * kFdGridRows * kFdPerCell;  // 1,820
inline constexpr int kFdFeatures = 200;
inline constexpr int kFdRefineHalfWindow = 5;  // golden's subpixel_half_window

inline constexpr int kFdSmallRows = 48;
inline constexpr int kFdSmallCols = 64;
inline constexpr int kFdSmallGridCols = 4;
inline constexpr int kFdSmallGridRows = 2;
inline constexpr int kFdSmallPerCell = 8;
inline constexpr int kFdSmallCells = kFdSmallGridCols * kFdSmallGridRows;  // 8
inline constexpr int kFdSmallCandidates =
    kFdSmallGridCols * kFdSmallGridRows * kFdSmallPerCell;  // 64
inline constexpr int kFdSmallFeatures = 16;

inline constexpr int kScoreRows = 480;
inline constexpr int kScoreCols = 752;
}  // namespace navion::tops
