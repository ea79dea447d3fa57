#pragma once
// How the process's allocator treats the memory it frees.

namespace uavtrack::config {

// Keeps what the process frees, for its next allocations, instead of returning it to the kernel
// (glibc's malloc): large buffers come from the heap rather than from a mapping of their own
// (up to 32 MiB), and the heap's top is never trimmed. So each page is faulted in once, not
// again every time a buffer of a megabyte is freed and made anew, as a pipeline built per
// recording and method by `eval`, or a detection run's growing image, would otherwise have it.
// Peak memory is the same or a little higher; the memory kept is reused, not leaked. Call first.
// False when the allocator refused a setting (it then keeps its own policy).
bool keep_freed_memory();

}  // namespace uavtrack::config
