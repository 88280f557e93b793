#pragma once
// A mission allocates and frees many large buffers at a steady rate: camera
// images (320 x 240 RGB), mini-maps (640 x 480 RGB), distance fields, request
// copies. glibc serves blocks above its mmap threshold with fresh mappings
// and hands free heap top back to the kernel, so every such buffer costs page
// faults on first touch. For an in-process mission the threshold and the
// trim limit are raised once: freed buffers are reused from the heap, and the
// heap is pre-faulted once (48 MB touched and freed). Memory
// use is bounded by the peak (tens of MB); results are unchanged.
namespace dvlc::tools {

// Idempotent; a no-op outside glibc.
void tune_allocator_for_missions();

}  // namespace dvlc::tools
