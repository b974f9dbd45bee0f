// Linked into fuzz_obj and fuzz_scene (whose scenes load OBJ meshes): operator new and delete
// that serve one allocation size, assimp's OBJ stream buffer, from a block kept between inputs;
// every other allocation goes to malloc and free, which AddressSanitizer checks as before.
//
// Why: assimp 5.2's ObjFileImporter constructs an IOStreamBuffer<char> whose constructor
// resizes its cache to 4096 * 4096 bytes (16 MiB, whatever the file's size) and fills it with
// '\n'. Under AddressSanitizer every such allocation is a fresh mmap (its secondary allocator
// maps each large chunk and unmaps it when it leaves the quarantine), so each input costs 16 MiB
// of page faults and kernel zeroing on top of the fill: about 20 ms, 50 inputs a second, where
// the other readers run at 400 to 2,500. The block is the buffer's only home; its bytes are
// still written (the fill) before anything reads them, and a use after free of it would not be
// seen, which the other assimp readers' harnesses (scene meshes) do not share.
#include <cstddef>
#include <cstdlib>
#include <mutex>
#include <new>

namespace {

constexpr std::size_t kBlockSize = std::size_t{4096} * 4096;

// One block, taken on first use and never returned; `busy` while assimp holds it.
struct Block {
  std::mutex mutex;
  void* memory = nullptr;
  bool busy = false;
};

Block& TheBlock() {
  static Block* block = new (std::malloc(sizeof(Block))) Block();  // never destroyed
  return *block;
}

void* Allocate(std::size_t size) {
  if (size == kBlockSize) {
    Block& b = TheBlock();
    std::lock_guard<std::mutex> lock(b.mutex);
    if (!b.busy) {
      if (b.memory == nullptr) b.memory = std::malloc(kBlockSize);
      if (b.memory != nullptr) {
        b.busy = true;
        return b.memory;
      }
    }
  }
  void* p = std::malloc(size == 0 ? 1 : size);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

void Release(void* p) noexcept {
  if (p == nullptr) return;
  Block& b = TheBlock();
  {
    std::lock_guard<std::mutex> lock(b.mutex);
    if (p == b.memory && b.busy) {
      b.busy = false;
      return;
    }
  }
  std::free(p);
}

}  // namespace

void* operator new(std::size_t size) { return Allocate(size); }
void* operator new[](std::size_t size) { return Allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return Allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return Allocate(size);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { Release(p); }
void operator delete[](void* p) noexcept { Release(p); }
void operator delete(void* p, std::size_t) noexcept { Release(p); }
void operator delete[](void* p, std::size_t) noexcept { Release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { Release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { Release(p); }
