#include "cli/stdout_output.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <unistd.h>

#include "brougham/core/diagnostics.hpp"

namespace brougham::cli {

namespace {

// A folder of its own (mkdtemp), removed with what is in it.
class ScratchFolder {
public:
    ScratchFolder() {
        std::string name = (std::filesystem::temp_directory_path() / "brougham-stdout-XXXXXX");
        if (!mkdtemp(name.data()))
            throw Error("-o -: cannot create a scratch folder: " +
                        std::string(std::strerror(errno)));
        path_ = name;
    }
    ~ScratchFolder() {
        std::error_code ignored;
        std::filesystem::remove_all(path_, ignored);
    }
    ScratchFolder(const ScratchFolder&) = delete;
    ScratchFolder& operator=(const ScratchFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

} // namespace

void check_stdout_takes_an_image() {
    if (isatty(STDOUT_FILENO) == 1)
        throw Error("-o -: stdout is a terminal; send the image to a file or a pipe "
                    "(-o - > out.png)");
}

WriteSummary
write_to_stdout(const std::function<WriteSummary(const std::filesystem::path&)>& write) {
    const ScratchFolder scratch;
    const std::filesystem::path file = scratch.path() / "frame.png";
    const WriteSummary summary = write(file);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    std::fflush(stdout);
    for (std::size_t done = 0; done < bytes.size();) {
        const ssize_t n = ::write(STDOUT_FILENO, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0)
            throw Error("-o -: cannot write to stdout: " + std::string(std::strerror(errno)));
        done += std::size_t(n);
    }
    return summary;
}

} // namespace brougham::cli
