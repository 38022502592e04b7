#include <waymark/io/internal/decoder_messages.h>

#include <unistd.h>

#include <cstdio>
#include <memory>

namespace waymark::internal {
namespace {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

// Restores standard error when it goes out of scope, also when `decode` throws.
class StderrRedirect {
 public:
  explicit StderrRedirect(int target_fd) : saved_fd_(::dup(STDERR_FILENO)) {
    std::fflush(stderr);
    if (saved_fd_ >= 0) ::dup2(target_fd, STDERR_FILENO);
  }
  StderrRedirect(const StderrRedirect&) = delete;
  StderrRedirect& operator=(const StderrRedirect&) = delete;
  ~StderrRedirect() {
    std::fflush(stderr);
    if (saved_fd_ < 0) return;
    ::dup2(saved_fd_, STDERR_FILENO);
    ::close(saved_fd_);
  }

 private:
  int saved_fd_;
};

std::string read_all(std::FILE* file) {
  std::string text;
  std::rewind(file);
  char buffer[512];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) text.append(buffer, n);
  return text;
}

// "line one\nline two\n" -> "line one; line two": one message that fits in a record.
std::string joined_lines(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    if (end > start) {
      if (!out.empty()) out += "; ";
      out.append(text, start, end - start);
    }
    start = end + 1;
  }
  return out;
}

}  // namespace

std::string decoder_messages_of(const std::function<void()>& decode) {
  const std::unique_ptr<std::FILE, FileCloser> capture(std::tmpfile());
  if (!capture) {  // no temporary file: decode anyway, the messages then reach the terminal
    decode();
    return {};
  }
  {
    const StderrRedirect redirect(::fileno(capture.get()));
    decode();
  }
  return joined_lines(read_all(capture.get()));
}

}  // namespace waymark::internal
