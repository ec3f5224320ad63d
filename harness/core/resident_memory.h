// Memory that forked processes read or reuse, kept cheap to touch.
//
// On the virtual machines phongcheck runs on, a process's first touch of a
// page costs microseconds, even of a page its parent already had (measured:
// a child reading 128 MiB it inherited, 150 ms in 4 KiB pages, 4–7 ms in
// 2 MiB ones). A server's children and a worker's later steps pay that
// again and again unless the pages are few and kept.
#pragma once

#include <cstddef>

namespace phongcheck {

// In a process about to fork many children (serve, once it has made what
// they inherit): its large anonymous mappings moved into transparent huge
// pages (madvise MADV_COLLAPSE, Linux 6.1+), so a child reads them at a
// touch per 2 MiB. Only mappings mostly resident: a sparse one (a
// sanitizer's shadow) is left alone. Best effort: a kernel without it
// leaves them as they are. Returns the bytes it moved.
std::size_t collapseIntoHugePages();

// Every phongcheck process, first thing: blocks under 32 MiB (images,
// rasters) come from the heap and stay there once freed (up to 64 MiB at
// its top), not fresh mmaps that fault in again on every allocation
// (measured: a run's second reference render ~11.7 ms -> ~1.6 ms).
void keepLargeBlocksInTheHeap();

// In a worker, before its first step: the heap starts with 24 MiB touched
// once, in huge pages where the kernel has them, so a step's images and
// Mesa's buffers land on pages already touched (measured: the served
// ladder 205 -> 156 ms on 2 cores, medians of 9 alternating runs).
void pretouchHeap();

}  // namespace phongcheck
