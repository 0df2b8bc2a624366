// Nothing is ever destroyed by an output path: every --out that is not new,
// empty or an earlier skyherd output (with --overwrite) is refused with exit
// status 2 and nothing touched; failed runs leave nothing; killed runs'
// temporaries are cleared by the next run; a full disk is an error naming
// the file (exit 5), never a truncated result.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "apps/run_dir.hpp"
#include "core/file_io.hpp"
#include "tests/test_outputs_support.hpp"
#include "tests/test_tmpfs.hpp"

namespace skyherd {
namespace {

using namespace test;

// ------------------------------------------------------------ refused places

TEST(OutputPaths, RunRefusesEveryPlaceThatIsNeitherNewNorItsOwn) {
  const fs::path d = scratch_with_bystanders("refused");
  const fs::path work = d / "work";
  fs::create_directories(work / "foreign");
  std::ofstream(work / "foreign" / "data.csv") << "1,2,3\n";
  fs::create_directory_symlink(work / "foreign", work / "link");
  const auto before = snapshot(d);
  // place -> what the message says
  const std::vector<std::pair<std::string, std::string>> places = {
      {".", "is the working directory"},
      {"..", "is an ancestor of the working directory"},
      {"foreign/..", "is the working directory"},
      {"/", "is an ancestor of the working directory"},
      {"S.yaml", "is an input of this command"},
      {"keep.txt", "is a file, not a directory"},
      {"/dev/null", "is a character device"},
      {"foreign", "exists and was not written by skyherd"},
      {"link", "is a symbolic link"},
      {"keep.txt/sub", "a parent of it is not a directory"},
  };
  for (const auto& [place, why] : places) {
    SCOPED_TRACE(place);
    for (const char* extra : {"", " --overwrite"}) {
      const CliResult r = skyherd_in(work, "run S.yaml --out " + place + kQuick + extra);
      EXPECT_EQ(r.status, 2) << r.err;
      EXPECT_TRUE(one_line(r.err)) << r.err;
      EXPECT_TRUE(contains(r.err, "--out " + place + ": " + why)) << r.err;
      EXPECT_EQ(r.out, "");
    }
  }
  EXPECT_TRUE(snapshot(d) == before) << "a refused --out touched something";
  // Even when the working directory is an earlier output of skyherd's own.
  ASSERT_EQ(skyherd_in(work, "run S.yaml --out prev" + kQuick).status, 0);
  const auto prev = snapshot(d);
  for (const std::string place : {".", ".."}) {
    const CliResult r = skyherd_in(work / "prev", "run ../S.yaml --overwrite --out " + place + kQuick);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(contains(r.err, "working directory")) << r.err;
  }
  EXPECT_TRUE(snapshot(d) == prev);
}

TEST(OutputPaths, AuditAndRenderRefuseTheirInputs) {
  const fs::path d = scratch_with_bystanders("inputs");
  const fs::path work = d / "work";
  ASSERT_EQ(skyherd_in(work, "run S.yaml --out R" + kQuick).status, 0);
  fs::copy_file(work / "R" / "trajectory.csv", work / "T.csv");
  const auto before = snapshot(d);
  const std::string radii = " --r-indiv 0.25 --r-safe 0.5";
  for (const std::string& args : std::vector<std::string>{"audit T.csv --out T.csv" + radii, "audit R/trajectory.csv --out R --overwrite" + radii,
        "audit T.csv --scenario S.yaml --out S.yaml", "render R --out R --overwrite -q",
        "render R --out . --overwrite -q", "render R --out .. -q"}) {
    SCOPED_TRACE(args);
    const CliResult r = skyherd_in(work, args);
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_TRUE(one_line(r.err)) << r.err;
  }
  EXPECT_TRUE(snapshot(d) == before);
}

TEST(OutputPaths, EarlierOutputIsReplacedOnlyWithOverwrite) {
  const fs::path d = scratch_with_bystanders("overwrite");
  const fs::path work = d / "work";
  ASSERT_EQ(skyherd_in(work, "run S.yaml --out D --seed 1" + kQuick).status, 0);
  const auto first = snapshot(work / "D");
  EXPECT_EQ(first.count(kOutputMarker), 1u) << "no marker";
  const CliResult again = skyherd_in(work, "run S.yaml --out D --seed 2" + kQuick);
  EXPECT_EQ(again.status, 2) << again.err;
  EXPECT_TRUE(contains(again.err, "holds an earlier output of `skyherd run`: give --overwrite")) << again.err;
  EXPECT_TRUE(snapshot(work / "D") == first);
  const CliResult replaced = skyherd_in(work, "run S.yaml --out D --seed 2 --overwrite" + kQuick);
  ASSERT_EQ(replaced.status, 0) << replaced.err;
  EXPECT_EQ(nlohmann::json::parse(read_text(work / "D" / "summary.json"))["seed"], 2);
  EXPECT_NE(read_text(work / "D" / "trajectory.csv"), first.at("trajectory.csv"));
  EXPECT_TRUE(temporaries_in(work).empty());
  // An empty directory is as good as a new one (nothing in it to lose).
  fs::create_directory(work / "E");
  EXPECT_EQ(skyherd_in(work, "run S.yaml --out E" + kQuick).status, 0);
  EXPECT_TRUE(fs::exists(work / "E" / "summary.json"));
  EXPECT_EQ(read_text(d / "keep.txt"), "a file of the user's\n");
  EXPECT_EQ(read_text(work / "keep.txt"), "in the working directory\n");
}

TEST(OutputPaths, FailedRunRemovesTheParentsItCreated) {
  const fs::path d = scratch_with_bystanders("parents");
  const fs::path work = d / "work";
  const auto before = snapshot(d);
  // A cohesion weight near DBL_MAX: non-finite state at step 0, exit 3.
  const std::string nonfinite = " --set sheep.model.w_coh=1e308 -q";
  CliResult r = skyherd_in(work, "run S.yaml --out a/b/c" + nonfinite);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_FALSE(fs::exists(work / "a"));
  // Parents that were there stay, with what they hold.
  r = skyherd_in(work, "run S.yaml --out ../notes/x/y" + nonfinite);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_TRUE(snapshot(d) == before);
}

// ------------------------------------------------------------ stale temporaries

pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return pid;
}

TEST(StaleTemporaries, AKilledRunsTemporaryIsRemovedByTheNextRun) {
  const fs::path d = scratch_with_bystanders("killed");
  const fs::path work = d / "work";
  // A long run, killed (SIGKILL) once its temporary exists.
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::chdir(work.c_str());
    ::freopen("/dev/null", "w", stdout);
    ::freopen("/dev/null", "w", stderr);
    ::execl(kSkyherdBin.c_str(), kSkyherdBin.c_str(), "run", "S.yaml", "--out", "D", "-q", nullptr);
    ::_exit(127);
  }
  const fs::path tmp = work / (".D.tmp-" + std::to_string(pid));
  const auto t0 = std::chrono::steady_clock::now();
  while (!fs::exists(tmp / "scenario.yaml") && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(20))
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run ended before it was killed";
  ASSERT_TRUE(fs::exists(tmp)) << "no temporary to clear";
  EXPECT_FALSE(fs::exists(work / "D"));

  // Temporaries that are not to go: one whose owner still holds its marker's
  // lock (a live process on another host sharing the directory), and
  // look-alikes that are not skyherd's.
  const pid_t gone = dead_pid();
  const fs::path held = work / (".H.tmp-" + std::to_string(gone));
  fs::create_directory(held);
  std::ofstream(held / kOutputMarker) << output_marker_text("run");
  const int lock = ::open((held / kOutputMarker).c_str(), O_RDONLY);
  ASSERT_EQ(::flock(lock, LOCK_EX | LOCK_NB), 0);
  const fs::path not_ours_file = work / (".notes.tmp-" + std::to_string(gone));
  const fs::path not_ours_dir = work / (".cache.tmp-" + std::to_string(gone));
  std::ofstream(not_ours_file) << "an editor's file\n";
  fs::create_directory(not_ours_dir);
  std::ofstream(not_ours_dir / "data") << "data\n";

  ASSERT_EQ(skyherd_in(work, "run S.yaml --out E" + kQuick).status, 0);
  EXPECT_FALSE(fs::exists(tmp)) << "the killed run's temporary is still there";
  EXPECT_TRUE(fs::exists(held / kOutputMarker)) << "a locked temporary was removed";
  EXPECT_TRUE(fs::exists(not_ours_file));
  EXPECT_TRUE(fs::exists(not_ours_dir / "data"));
  ::close(lock);  // its owner is gone now
  ASSERT_EQ(skyherd_in(work, "run S.yaml --out F" + kQuick).status, 0);
  EXPECT_FALSE(fs::exists(held));
  EXPECT_TRUE(fs::exists(not_ours_file));
  EXPECT_TRUE(fs::exists(not_ours_dir / "data"));
  EXPECT_EQ(read_text(work / "keep.txt"), "in the working directory\n");
}

// ------------------------------------------------------------ checked writes

TEST(FileIo, AFailedWriteNamesTheFile) {
  // /dev/full: every write fails with ENOSPC, as on a full disk.
  try {
    write_file("/dev/full", "x");
    ADD_FAILURE() << "no error";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.error_number, ENOSPC);
    EXPECT_EQ(std::string(e.what()), "cannot write /dev/full: " + std::string(std::strerror(ENOSPC)));
  }
  const fs::path d = scratch_path("fileio", "dir");
  fs::create_directories(d);
  EXPECT_THROW(write_file((d / "no" / "such" / "dir").string(), "x"), WriteError);
  write_file((d / "a.txt").string(), std::string(100000, 'a'));
  EXPECT_EQ(read_file((d / "a.txt").string()), std::string(100000, 'a'));
  EXPECT_THROW(read_file((d / "missing").string()), std::runtime_error);
  fs::remove_all(d);
}

TEST(FileIo, AtomicWriteOnAFullDiskKeepsTheOldFile) {
  const fs::path d = scratch_path("fileio", "full");
  Tmpfs fs_(d, 64 * 1024);
  if (!fs_.ok()) GTEST_SKIP() << fs_.why();
  const std::string path = (d / "results.csv").string();
  write_file_atomic(path, "old\n");
  fs_.leave_free(d / "filler", 0);
  try {
    write_file_atomic(path, "new\n");
    ADD_FAILURE() << "no error";
  } catch (const WriteError& e) {
    EXPECT_EQ(e.error_number, ENOSPC);
    EXPECT_TRUE(contains(e.what(), "cannot write " + path + ": ")) << e.what();
  }
  EXPECT_EQ(read_file(path), "old\n");
  EXPECT_TRUE(temporaries_in(d).empty());
  // A small file is where an unchecked close loses the error.
  EXPECT_THROW(write_file((d / "small.json").string(), "{}\n"), WriteError);
}

TEST(FullDisk, ARunNeverLeavesATruncatedResult) {
  const fs::path root = scratch_with_bystanders("fulldisk");
  const fs::path mnt = root / "mnt";
  Tmpfs tmpfs(mnt, 128 * 1024);
  if (!tmpfs.ok()) GTEST_SKIP() << tmpfs.why();
  std::ofstream(mnt / "keep.txt") << "on the small disk\n";
  const fs::path filler = mnt / "filler";
  // Each page more gets the run one file further, so every file of the run
  // (summary.json last) meets the full disk once.
  int failed = 0, done = 0;
  for (size_t pages = 0; pages <= 20 && done == 0; ++pages) {
    SCOPED_TRACE(std::to_string(pages) + " free pages");
    tmpfs.leave_free(filler, pages);
    const CliResult r = skyherd_in(root / "work", "run S.yaml --out ../mnt/runs/D" + kQuick);
    if (r.status == 0) {
      ++done;
      const auto j = nlohmann::json::parse(read_text(mnt / "runs" / "D" / "summary.json"));
      EXPECT_EQ(nlohmann::json::parse(r.out), j);
      const long steps = j["steps"].get<long>();
      const std::string traj = read_text(mnt / "runs" / "D" / "trajectory.csv");
      EXPECT_EQ(std::count(traj.begin(), traj.end(), '\n'), (steps + 1) * 15 + 1);
      for (const char* f : {"scenario.yaml", "events.csv", "clusters.csv", "predicted_paths.csv"})
        EXPECT_GT(fs::file_size(mnt / "runs" / "D" / f), 0u) << f;
    } else {
      ++failed;
      EXPECT_EQ(r.status, 5) << r.err;
      EXPECT_TRUE(contains(r.err, "cannot write ")) << r.err;
      EXPECT_TRUE(contains(r.err, std::strerror(ENOSPC))) << r.err;
      EXPECT_FALSE(fs::exists(mnt / "runs")) << "a failed run left its directory (or the parent it made)";
      EXPECT_EQ(r.out, "");
    }
    EXPECT_EQ(temporaries_in(mnt), std::vector<std::string>{});
    EXPECT_EQ(read_text(mnt / "keep.txt"), "on the small disk\n");
  }
  EXPECT_GE(failed, 8) << "the run fit in too few pages to meet the full disk in each file";
  EXPECT_EQ(done, 1) << "the run never fit";
}

}  // namespace
}  // namespace skyherd
