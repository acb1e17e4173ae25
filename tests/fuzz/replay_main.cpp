// Runs the fuzz target's entry point over files, for builds without libFuzzer (gcc):
// `asset_reader_replay FILE...` exits non-zero only if the target crashes or aborts.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size);

int main(int argc, char** argv) {
  // A replay of nothing proves nothing: the corpus must be there.
  if (argc < 2) {
    std::fputs("asset_reader_replay: CHECK(inputs given) failed: pass the corpus files\n", stderr);
    return 1;
  }
  for (int i = 1; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "asset_reader_replay: CHECK(readable) failed: %s\n", argv[i]);
      return 1;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
  }
  std::printf("replayed %d inputs\n", argc - 1);
  return 0;
}
