// io::AtomicFile (docs/reliability.md, "Outputs"): two writers of one path at once, each with a
// temporary file of its own; what is refused before writing; and io::parse_json's depth bound and
// json_excerpt's short quotes (docs/reliability.md, "Input").
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.h"
#include "io/folder_lock.h"
#include "io/temp_files.h"
#include "io/temp_folder.h"
#include "base/error.h"
#include "io/json_text.h"
#include "support/results_files.h"

namespace evovox::io {
namespace {

namespace fs = std::filesystem;

struct Scratch {
  fs::path path = fs::temp_directory_path() / ("evovox-atomic-" + std::to_string(::getpid()));
  Scratch() { fs::create_directories(path); }
  ~Scratch() { fs::remove_all(path); }
};

TEST(AtomicOutput, TwoWritersOfOnePathEachHaveTheirOwnTemporaryFile) {
  const Scratch dir;
  const std::string path = (dir.path / "x.json").string();
  AtomicFile first(path), second(path);
  first.write("first");
  second.write("second");
  first.commit();
  EXPECT_EQ(test::read_file(path), "first");
  second.commit();  // with one shared X.tmp, this rename failed: the first had taken the file
  EXPECT_EQ(test::read_file(path), "second");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()), 1);
}

TEST(AtomicOutput, DirectoriesAndMissingFoldersAreRefusedByName) {
  const Scratch dir;
  EXPECT_THROW(check_output_path(dir.path.string(), "-o"), OutputError);
  try {
    check_output_path((dir.path / "no/x.json").string(), "-o");
    ADD_FAILURE() << "no error";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir.path / "no/x.json").string() + ": the folder " + (dir.path / "no").string() + " does not exist");
  }
  EXPECT_NO_THROW(check_output_path("/dev/null", "-o"));  // written through, never replaced
  EXPECT_NO_THROW(check_output_path((dir.path / "new.json").string(), "-o"));
}

unsigned mode_of(const fs::path& p) {
  struct stat info {};
  return ::stat(p.c_str(), &info) == 0 ? info.st_mode & 07777 : 0;
}

TEST(AtomicOutput, AReplacedFileKeepsItsMode) {
  const Scratch dir;
  const fs::path path = dir.path / "private.json";
  std::ofstream(path) << "old";
  ::chmod(path.c_str(), 0600);
  write_file_atomic(path.string(), "new");
  EXPECT_EQ(test::read_file(path.string()), "new");
  EXPECT_EQ(mode_of(path), 0600u);  // was 0644 (0666 less the umask)
  ::chmod(path.c_str(), 0640);
  write_file_atomic(path.string(), "newer", Links::Refuse);
  EXPECT_EQ(mode_of(path), 0640u);
}

// A link planted in a results folder: neither a file written there (Links::Refuse) nor a lock
// (O_NOFOLLOW) touches its target.
TEST(AtomicOutput, AResultsFolderFileOrLockIsNotWrittenThroughALink) {
  const Scratch dir;
  const fs::path target = dir.path / "precious";
  std::ofstream(target) << "precious";
  fs::create_symlink(target, dir.path / "checkpoint.json");
  fs::create_symlink(target, dir.path / ".lock");
  try {
    write_file_atomic((dir.path / "checkpoint.json").string(), "x", Links::Refuse);
    ADD_FAILURE() << "written through the link";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir.path / "checkpoint.json").string() +
                                         ": is a symbolic link; a file inside a results folder is not written "
                                         "through a link (remove it)");
  }
  EXPECT_THROW(FolderLock{dir.path.string()}, OutputError);
  EXPECT_EQ(test::read_file(target.string()), "precious");  // the lock truncated it to the PID
  EXPECT_TRUE(fs::is_symlink(dir.path / "checkpoint.json"));
  write_file_atomic((dir.path / "named.json").string(), "x");  // an output the user names: followed
  fs::create_symlink(target, dir.path / "named-link.json");
  write_file_atomic((dir.path / "named-link.json").string(), "followed");
  EXPECT_EQ(test::read_file(target.string()), "followed");
}

std::size_t entries(const fs::path& p) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(p), fs::directory_iterator()));
}

TEST(TempFolder, IsPrivateUnforeseeableAndGoesWithItsFiles) {
  const Scratch dir;
  {
    TempFolder a(dir.path.string(), "work-", "--video"), b(dir.path.string(), "work-", "--video");
    EXPECT_NE(a.path(), b.path());
    EXPECT_EQ(mode_of(a.path()), 0700u);
    std::ofstream(a.file("video.mp4")) << "v";
    std::ofstream(a.file("ffmpeg.log")) << "l";
    write_file_atomic(a.file("trajectory.json"), "{}");
    EXPECT_EQ(entries(a.path()), 3u);
  }
  EXPECT_EQ(entries(dir.path), 0u);
}

// The process ends by SIGTERM while the folder holds files (evaluate --video killed mid-way): the
// handler removes the files, then the folder.
TEST(TempFolder, SigtermRemovesItAndItsFiles) {
  const Scratch dir;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    remove_temp_files_on_signals();
    TempFolder work(dir.path.string(), ".evovox-video-", "--video");
    std::ofstream(work.file("video.mp4")) << "partial";
    std::ofstream(work.file("ffmpeg.log")) << "log";
    AtomicFile in_flight((dir.path / "v.mp4").string());
    ::raise(SIGTERM);
    ::_exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGTERM) << status;
  EXPECT_EQ(entries(dir.path), 0u);
}

TEST(JsonText, NestingIsBoundedAndQuotesAreShort) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  try {
    parse_json(deep, "deep.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "deep.json: nested deeper than 64 levels (at byte 64)");
  }
  EXPECT_NO_THROW(parse_json("{\"a\": \"[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[[\"}", "s"));
  EXPECT_THROW(parse_json("[1e400]", "big.json"), InputError);
  EXPECT_EQ(json_excerpt(nlohmann::json::parse("[1, 2, 3, 4]")), "[1,2,3,4]");
  EXPECT_EQ(json_excerpt(nlohmann::json(std::vector<int>(1000, 7))), "an array of 1000 items");
  EXPECT_EQ(json_excerpt(nlohmann::json(std::string(500, 'a'))).size(), 63u);
}

// A writer killed mid-write (SIGKILL, or MPI_Abort ending rank 0 while other runs write) leaves
// NAME.tmp-PID-N; in a folder whose writers are excluded, those and only those are removed.
TEST(AtomicOutput, LeftoverTemporariesOfKilledWritersAreRemovedAndNothingElse) {
  const fs::path dir = fs::temp_directory_path() / ("evovox-leftovers-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "best" / "ground");
  for (const char* name : {"checkpoint.json.tmp-4242-0", "best/ground/gen-0003.json.tmp-17-12", "keep.tmp-12-x",
                           "keep.tmp-", "keep.json", ".tmp-1-2", "tmp-1-2"}) {
    std::ofstream(dir / name) << "x";
  }
  fs::create_symlink(dir / "keep.json", dir / "link.tmp-5-6");
  EXPECT_EQ(remove_leftover_temporaries(dir.string()), 2);
  EXPECT_FALSE(fs::exists(dir / "checkpoint.json.tmp-4242-0"));
  EXPECT_FALSE(fs::exists(dir / "best/ground/gen-0003.json.tmp-17-12"));
  for (const char* name : {"keep.tmp-12-x", "keep.tmp-", "keep.json", ".tmp-1-2", "tmp-1-2"}) {
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  }
  EXPECT_TRUE(fs::is_symlink(dir / "link.tmp-5-6"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace evovox::io
