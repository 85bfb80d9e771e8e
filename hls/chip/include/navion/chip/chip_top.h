// Synthesizable entry point of the whole chip (tops/chip_top.cpp): the
// vision front end (chip_vfe.h), the IMU front end (chip_ife.h) and the
// back end (chip_be.h) on the memories the top holds across calls, in
// golden VioPipeline's order (golden/vio/src/pipeline.cpp). The
// initialization's estimate (golden's Initializer: rest, motion, gravity)
// stays on the host: before it the chip reports each keyframe's features
// and IMU interval, and the host answers with kChipOpInitialize.
#pragma once

#include <cstdint>

#include "navion/chip/chip_be.h"
#include "navion/chip/chip_ife.h"
#include "navion/chip/chip_vfe.h"

namespace navion::kernels::chip {

enum chip_op : int {
  kChipOpConfigure = 0,   // regs, maps, cam: decode, load, reset every memory
  kChipOpImu = 1,         // n_imu samples into the IMU FIFO
  kChipOpFrame = 2,       // one frame at t_ns (left, right)
  kChipOpInitialize = 3,  // *init: the first state, its prior, the last keyframe's features
  kChipOpFinish = 4,      // *points: the window's landmarks
};

inline constexpr int kImuBlock = 64;  // IMU samples per kChipOpImu call

// Status bits (chip_frame_out::status and the top's return value).
inline constexpr unsigned kChipNotConfigured = 1u << 0;  // an op before kChipOpConfigure
inline constexpr unsigned kChipImuFull = 1u << 1;        // the IMU FIFO dropped samples
inline constexpr unsigned kChipTimeOrder = 1u << 2;      // frame time not after the previous
inline constexpr unsigned kChipNotReady = 1u << 3;       // initialize before any keyframe
inline constexpr unsigned kChipWindowFull = 1u << 4;     // the BE window was full (no keyframe)

struct chip_init_in {
  std::int64_t t_ns;
  be_state x0;
  double info[be::kS * be::kS];  // prior information, row-major
};

// What one frame (or the initialization) reports.
struct chip_frame_out {
  unsigned status;
  vfe_frame_out vfe;         // the front end's report
  track_memory tracks;       // the tracking data memory after the frame
  ife::interval_report imu;  // the IMU between the previous frame and this one
  int initialized;           // the back end holds a window
  int be_keyframe;           // this keyframe went through the back end
  double R[9], p[3];         // the frame's pose (initialized): R_w_b row-major, p_w_b
  chip_preint keyframe_imu;  // a keyframe before the initialization: its IMU interval
  be_report be;              // be_keyframe or an initialization
  int window;                // keyframes, initialization: the window after it (states, time stamps,
                             // first id); 0 on the other frames
  std::uint32_t first_id;
  std::int64_t t[kHorizon];
  be_state x[kHorizon];
  int finished;  // map points of the marginalized keyframe
  map_point points[kFinishedPoints];
};

struct chip_points_out {
  int count;
  map_point p[kLandmarks];
};

}  // namespace navion::kernels::chip

// op kChipOpConfigure: regs (the register file), maps (UR's remap grids:
// left x, left y, right x, right y) and *cam (the back end's camera: the
// left rectified camera in the body frame, which the host derives from the
// calibration with the rectification, as it derives the grids); returns
// configuration error bits (kCfg*). kChipOpImu: samples 0 .. n_imu-1
// (n_imu <= kImuBlock): imu_t[k] and imu_words[6 k ..] (gyro x y z rad/s,
// accel x y z m/s^2, binary32); returns the samples taken. kChipOpFrame:
// the frame at t_ns, *out. kChipOpInitialize: *init; *out (window, report).
// kChipOpFinish: *points. Every op but configure and imu returns the status
// bits of its report.
extern "C" int navion_chip_top(int op, const std::uint32_t regs[navion::chip::kRegCount],
                               const navion::kernels::ur::node maps[4 * navion::tops::kUrNodes],
                               const navion::kernels::be::vision_camera* cam, int n_imu,
                               const std::int64_t imu_t[navion::kernels::chip::kImuBlock],
                               const std::uint32_t imu_words[navion::kernels::chip::kImuWords *
                                                             navion::kernels::chip::kImuBlock],
                               std::int64_t t_ns,
                               const std::uint8_t left[navion::kernels::chip::kPixels],
                               const std::uint8_t right[navion::kernels::chip::kPixels],
                               const navion::kernels::chip::chip_init_in* init,
                               navion::kernels::chip::chip_frame_out* out,
                               navion::kernels::chip::chip_points_out* points);
