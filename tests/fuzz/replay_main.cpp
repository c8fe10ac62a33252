// The corpus replay: calls a fuzz target's LLVMFuzzerTestOneInput on every file of the folders
// (or files) given, in name order, without libFuzzer. Built with the project's compiler in every
// build, so ctest replays the seed corpus and every regression input; a failed check aborts
// with the file's name printed first.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

int main(int argc, char** argv) {
    namespace fs = std::filesystem;
    std::vector<fs::path> inputs;
    for (int i = 1; i < argc; ++i) {
        const fs::path path(argv[i]);
        std::error_code ec;
        if (fs::is_directory(path, ec)) {
            for (const fs::directory_entry& e : fs::directory_iterator(path))
                if (e.is_regular_file()) inputs.push_back(e.path());
        } else if (fs::is_regular_file(path, ec)) {
            inputs.push_back(path);
        } else if (i == 1) {
            std::fprintf(stderr, "replay: the corpus %s does not exist\n", argv[i]);
            return 1;
        }
        // A later folder (the regressions) may not exist yet: no crash found so far.
    }
    std::sort(inputs.begin(), inputs.end());
    if (inputs.empty()) {
        std::fprintf(stderr, "replay: expected at least one input in %s\n", argc > 1 ? argv[1] : "(no folder given)");
        return 1;
    }
    for (const fs::path& path : inputs) {
        std::ifstream in(path, std::ios::binary);
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "replay: %s (%zu bytes)\n", path.filename().string().c_str(), bytes.size());
        std::fflush(stderr);
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    }
    std::printf("replay: %zu inputs, every check passed\n", inputs.size());
    return 0;
}
