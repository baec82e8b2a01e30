// SPDX-License-Identifier: MIT
/// @file
/// SILT_ALWAYS_INLINE: for the neighbour scan on the path of every pair loop.
#pragma once

/// Marks the functions between a pair loop and its per-pair body (the cell list's neighbour
/// visit and its distance scan), so that the body is inlined into the loop however large the
/// translation unit is. Without it GCC's unit-growth limits leave them out of line in a program
/// that instantiates many solver types (docs/throughput.md, "Why the code is shaped so").
#if defined(__GNUC__) || defined(__clang__)
#define SILT_ALWAYS_INLINE [[gnu::always_inline]] inline
/// After a lambda's parameter list: `[&](int j) SILT_ALWAYS_INLINE_LAMBDA { ... }`.
#define SILT_ALWAYS_INLINE_LAMBDA __attribute__((always_inline))
#else
#define SILT_ALWAYS_INLINE inline
#define SILT_ALWAYS_INLINE_LAMBDA
#endif
