// Loop and function directives for the kernels, one spelling for every tool.
//
// A kernel writes NAVION_PIPELINE(1), NAVION_UNROLL(4), NAVION_UNROLL_FULL,
// NAVION_PIPELINE_OFF or NAVION_INDEPENDENT on the line right before a loop
// (after its label), and NAVION_INLINE in front of a helper function's
// return type. NAVION_INDEPENDENT promises that no iteration reads or writes
// memory another iteration writes (clang: vectorize(assume_safety), whose
// llvm.loop.parallel_accesses rtl_gen's modulo scheduler honours by not
// ordering a store and the next iteration's access to the same bank):
//
//   scan_cols:
//   NAVION_PIPELINE(1)
//   for (int c = 0; c < COLS; ++c) { ... }
//
// What the macros become:
//   clang (native C-sim and rtl_gen)  `#pragma clang loop ...`, which clang 16
//                                     keeps as llvm.loop metadata
//                                     (pipeline.initiationinterval,
//                                     pipeline.disable, unroll.count,
//                                     unroll.full) for rtl_gen's passes.
//   NAVION_HLS_VENDOR defined         `#pragma HLS loop ...` / `function ...`
//                                     in the before-the-loop form of
//                                     commercial C++ HLS tools that use it
//                                     (SmartHLS syntax). Tools that want the
//                                     pipeline pragma inside the loop body
//                                     take the same settings from a directive
//                                     file keyed by the loop labels.
//   any other compiler (g++)          `#pragma GCC unroll N` for unrolling,
//                                     nothing for pipelining.
//
// Loop labels name loops in reports; a kernel header wraps its code in
// NAVION_KERNEL_BEGIN / NAVION_KERNEL_END so that labels no goto uses do not
// warn.
// The directives never change what a kernel computes, only how it is built,
// so C-sim and RTL compute the same bits whichever spelling is active.
#pragma once

#define NAVION_PRAGMA_STR(x) _Pragma(#x)
#define NAVION_PRAGMA(x) NAVION_PRAGMA_STR(x)

#if defined(NAVION_HLS_VENDOR)
#define NAVION_PIPELINE(N) NAVION_PRAGMA(HLS loop pipeline II(N))
#define NAVION_PIPELINE_OFF
#define NAVION_UNROLL(N) NAVION_PRAGMA(HLS loop unroll factor(N))
#define NAVION_UNROLL_FULL NAVION_PRAGMA(HLS loop unroll)
#define NAVION_INLINE inline __attribute__((always_inline))
#define NAVION_INDEPENDENT NAVION_PRAGMA(HLS loop dependence false)
#elif defined(__clang__)
#define NAVION_PIPELINE(N) NAVION_PRAGMA(clang loop pipeline_initiation_interval(N))
#define NAVION_PIPELINE_OFF NAVION_PRAGMA(clang loop pipeline(disable))
#define NAVION_UNROLL(N) NAVION_PRAGMA(clang loop unroll_count(N))
#define NAVION_UNROLL_FULL NAVION_PRAGMA(clang loop unroll(full))
#define NAVION_INLINE inline __attribute__((always_inline))
#define NAVION_INDEPENDENT NAVION_PRAGMA(clang loop vectorize(assume_safety))
#elif defined(__GNUC__)
#define NAVION_PIPELINE(N)
#define NAVION_PIPELINE_OFF
#define NAVION_UNROLL(N) NAVION_PRAGMA(GCC unroll N)
#define NAVION_UNROLL_FULL NAVION_PRAGMA(GCC unroll 65534)
#define NAVION_INLINE inline __attribute__((always_inline))
#define NAVION_INDEPENDENT NAVION_PRAGMA(GCC ivdep)
#else
#define NAVION_PIPELINE(N)
#define NAVION_PIPELINE_OFF
#define NAVION_UNROLL(N)
#define NAVION_UNROLL_FULL
#define NAVION_INLINE inline
#define NAVION_INDEPENDENT
#endif

// Array partitioning: NAVION_ARRAY_PARTITION(var, kind, factor) as a
// statement after the array's declaration (or anywhere in the kernel for a
// global), kind one of complete, cyclic, block:
//
//   int16_t window[16];
//   NAVION_ARRAY_PARTITION(window, cyclic, 4);  // four banks, one port each
//
// complete gives every element its own bank (registers for constant
// indices); cyclic(N) puts element i in bank i % N; block(N) cuts the array
// into N runs of consecutive elements. Under rtl_gen the macro is a call of
// a marker function that rtl_gen removes when it splits the array (see
// rtl_gen/src/array_partition.h); elsewhere it is an empty statement.
#define NAVION_PARTITION_KIND_complete 0
#define NAVION_PARTITION_KIND_cyclic 1
#define NAVION_PARTITION_KIND_block 2
#if defined(NAVION_HLS_VENDOR)
#define NAVION_ARRAY_PARTITION(var, kind, factor) \
  NAVION_PRAGMA(HLS memory partition variable(var) type(kind) factor(factor))
#elif defined(NAVION_SYNTHESIS) && defined(__clang__)
extern "C" void navion_array_partition_marker(const volatile void* object, int kind, int factor);
#define NAVION_ARRAY_PARTITION(var, kind, factor)                       \
  navion_array_partition_marker(static_cast<const volatile void*>(var), \
                                NAVION_PARTITION_KIND_##kind, (factor))
#else
#define NAVION_ARRAY_PARTITION(var, kind, factor) static_cast<void>(0)
#endif

// Loop flattening: NAVION_FLATTEN on the line before the outer loop of a
// perfect two-deep nest (before its NAVION_PIPELINE, if any) makes one loop of
// rows x cols iterations, so a pipelined pixel loop does not drain and refill
// at every row:
//
//   rows_loop:
//   NAVION_FLATTEN
//   NAVION_PIPELINE(1)
//   for (int r = 0; r < ROWS; ++r)
//     for (int c = 0; c < COLS; ++c) { ... }
//
// Perfect: nothing but counter arithmetic between the loops and a constant
// inner trip count (rtl_gen/src/loop_flatten.h); rtl_gen says why when a nest
// is not. Under rtl_gen the macro is a call of a marker function that rtl_gen
// turns into loop metadata; elsewhere it is nothing.
#if defined(NAVION_HLS_VENDOR)
#define NAVION_FLATTEN NAVION_PRAGMA(HLS loop flatten)
#elif defined(NAVION_SYNTHESIS) && defined(__clang__)
extern "C" void navion_loop_flatten_marker();
#define NAVION_FLATTEN navion_loop_flatten_marker();
#else
#define NAVION_FLATTEN
#endif

// Hierarchy and dataflow.
//
// NAVION_NO_INLINE in front of a function's return type keeps the function
// a Verilog module of its own, instantiated where it is called (start/done
// handshake, its own report), instead of inlining it into the caller.
//
// NAVION_DATAFLOW as the first statement of a function makes it a dataflow
// region: every call in it is a process (a module of its own), and the
// processes run concurrently, connected by navion::stream FIFOs
// (navion/stream.h) declared in the region and by arrays handed from one
// process to the next (the reader starts when the writer is done). The
// region holds nothing but those declarations and the calls; C simulation
// runs the calls in program order. Under rtl_gen the macro is a call of a
// marker function; elsewhere it is nothing.
#if defined(NAVION_HLS_VENDOR)
#define NAVION_NO_INLINE __attribute__((noinline))
#define NAVION_DATAFLOW NAVION_PRAGMA(HLS function dataflow)
#elif defined(NAVION_SYNTHESIS) && defined(__clang__)
extern "C" void navion_dataflow_marker();
#define NAVION_NO_INLINE __attribute__((noinline, annotate("navion.no_inline")))
#define NAVION_DATAFLOW navion_dataflow_marker()
#elif defined(__clang__) || defined(__GNUC__)
#define NAVION_NO_INLINE __attribute__((noinline))
#define NAVION_DATAFLOW static_cast<void>(0)
#else
#define NAVION_NO_INLINE
#define NAVION_DATAFLOW static_cast<void>(0)
#endif

#if defined(__clang__) || defined(__GNUC__)
#define NAVION_KERNEL_BEGIN \
  _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wunused-label\"")
#define NAVION_KERNEL_END _Pragma("GCC diagnostic pop")
#else
#define NAVION_KERNEL_BEGIN
#define NAVION_KERNEL_END
#endif
