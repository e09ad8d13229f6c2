// The atomic output folder. Reference: the contract's "Outputs of solve" (files written into a
// fresh sibling folder renamed into place; nothing written on exit 2; a failed run leaves only
// summary.json) and the safety rule of output_folder.h (never replace a folder of foreign files).
#include "output/output_folder.h"

#include <sys/stat.h>

#include <cstdlib>
#include <fstream>
#include <atomic>
#include <set>
#include <thread>
#include <sstream>

#include <gtest/gtest.h>

namespace ascent {
namespace {
namespace fs = std::filesystem;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "ascent-output-folder-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    root_ = pattern;
  }
  void TearDown() override { fs::remove_all(root_); }

  // Every entry of `dir`, hidden ones included.
  static std::set<std::string> entries(const fs::path& dir) {
    std::set<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
    return names;
  }
  static std::string read(const fs::path& file) {
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
  }
  static void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

  fs::path root_;
};

TEST_F(OutputFolderTest, FilesAppearOnlyOnCommitAndNoStagingIsLeft) {
  const fs::path target = root_ / "out" / "mission";
  {
    StagedFolder folder(target);
    EXPECT_EQ(folder.staging().parent_path(), target.parent_path());  // a sibling: rename stays on one filesystem
    folder.write_file("summary.json", "{}\n");
    folder.write_file("trajectory.csv", "stage\n");
    EXPECT_FALSE(fs::exists(target));
    folder.commit();
  }
  EXPECT_EQ(entries(root_ / "out"), std::set<std::string>{"mission"});
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "trajectory.csv"}));
  EXPECT_EQ(read(target / "summary.json"), "{}\n");
}

TEST_F(OutputFolderTest, AbandonedFolderLeavesNothing) {
  const fs::path target = root_ / "mission";
  {
    StagedFolder folder(target);
    folder.write_file("summary.json", "{}\n");
    folder.write_file("trajectory.csv", "half a file");
    // no commit: an interrupted run or an exception
  }
  EXPECT_TRUE(entries(root_).empty());
}

TEST_F(OutputFolderTest, ReplacesAnEarlierRunWhole) {
  // The earlier run flew and wrote a trajectory; the new one failed and has only its summary.
  const fs::path target = root_ / "mission";
  fs::create_directory(target);
  write(target / "summary.json", "old\n");
  write(target / "trajectory.csv", "old rows\n");
  {
    StagedFolder folder(target);
    folder.write_file("summary.json", "new\n");
    folder.write_file("trajectory.csv", "rows of a failed flight\n");
    folder.remove_file("trajectory.csv");
    EXPECT_EQ(read(target / "summary.json"), "old\n");  // readers see the old run until the commit
    folder.commit();
  }
  EXPECT_EQ(entries(root_), std::set<std::string>{"mission"});
  EXPECT_EQ(entries(target), std::set<std::string>{"summary.json"});
  EXPECT_EQ(read(target / "summary.json"), "new\n");
}

TEST_F(OutputFolderTest, ReplacesARunThatWroteEveryFile) {
  // A run that ended ok and wrote all four files; the next one replaces them all.
  const fs::path target = root_ / "mission";
  fs::create_directory(target);
  for (const char* name : {"summary.json", "trajectory.csv", "injection-table.csv", "mission-resolved.yaml"}) {
    EXPECT_TRUE(is_ascent_output_file(name)) << name;
    write(target / name, "old\n");
  }
  EXPECT_EQ(kResolvedMissionFile, "mission-resolved.yaml");
  {
    StagedFolder folder(target);
    folder.write_file("summary.json", "new\n");
    folder.commit();
  }
  EXPECT_EQ(entries(target), std::set<std::string>{"summary.json"});
  EXPECT_FALSE(is_ascent_output_file("mission.yaml"));  // a mission of the user's is not ours to replace
}

TEST_F(OutputFolderTest, RefusesToReplaceAFolderOfForeignFiles) {
  const fs::path target = root_ / "precious";
  fs::create_directory(target);
  write(target / "thesis.tex", "years of work");
  EXPECT_THROW(StagedFolder{target}, OutputError);
  EXPECT_EQ(entries(root_), std::set<std::string>{"precious"});
  EXPECT_EQ(read(target / "thesis.tex"), "years of work");
}

TEST_F(OutputFolderTest, ChecksAgainAtCommit) {
  const fs::path target = root_ / "mission";
  StagedFolder folder(target);
  folder.write_file("summary.json", "{}\n");
  fs::create_directory(target);
  write(target / "notes.txt", "written during the flight");
  EXPECT_THROW(folder.commit(), OutputError);
  EXPECT_EQ(read(target / "notes.txt"), "written during the flight");
}

TEST_F(OutputFolderTest, TargetThatIsAFileIsAnError) {
  write(root_ / "mission", "a file");
  EXPECT_THROW(StagedFolder{root_ / "mission"}, OutputError);
  EXPECT_EQ(read(root_ / "mission"), "a file");
}

TEST_F(OutputFolderTest, ParentThatIsAFileIsAnError) {
  write(root_ / "file", "x");
  EXPECT_THROW(StagedFolder{root_ / "file" / "mission"}, OutputError);
  EXPECT_EQ(entries(root_), std::set<std::string>{"file"});
}

TEST_F(OutputFolderTest, RootAndCurrentFolderAreNeverTargets) {
  EXPECT_THROW(StagedFolder{"/"}, OutputError);
  // "." of a folder holding foreign files: refused rather than replaced.
  const fs::path cwd = fs::current_path();
  fs::current_path(root_);
  write(root_ / "mine.txt", "x");
  EXPECT_THROW(StagedFolder{"."}, OutputError);
  fs::current_path(cwd);
  EXPECT_EQ(entries(root_), std::set<std::string>{"mine.txt"});
}

TEST_F(OutputFolderTest, TrailingSlashNamesTheSameFolder) {
  {
    StagedFolder folder((root_ / "mission").string() + "/");
    folder.write_file("summary.json", "{}\n");
    folder.commit();
  }
  EXPECT_EQ(entries(root_), std::set<std::string>{"mission"});
}

TEST_F(OutputFolderTest, FolderGetsTheUmaskPermissionsNotMkdtemps) {
  const mode_t mask = ::umask(022);
  {
    StagedFolder folder(root_ / "mission");
    folder.commit();
  }
  ::umask(mask);
  struct stat info {};
  ASSERT_EQ(::stat((root_ / "mission").c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0755u);
}

// Two solves committing into one folder at once, round after round: each commit succeeds (the
// exchange has no window in which the target is missing), the folder holds one run's complete
// files, and nothing else is left beside it. The rename-away-then-rename-in commit lost about one
// race in 20, leaving a hidden .NAME.old-XXXXXX folder (issue 23, item 9). A race that happens
// not to interleave proves nothing, but this test cannot fail with a correct commit.
TEST_F(OutputFolderTest, Regression_ConcurrentSolvesLeftAnOldFolder) {
  const fs::path target = root_ / "run";
  std::atomic<int> failures{0};
  auto solve = [&](const std::string& who) {
    for (int round = 0; round < 200; ++round) {
      try {
        StagedFolder folder(target);
        folder.write_file("summary.json", who);
        folder.write_file("trajectory.csv", who);
        folder.commit();
      } catch (const OutputError&) {
        ++failures;
      }
    }
  };
  std::thread a(solve, "a"), b(solve, "b");
  a.join();
  b.join();
  EXPECT_EQ(failures.load(), 0);
  EXPECT_EQ(entries(root_), std::set<std::string>{"run"});
  EXPECT_EQ(entries(target), (std::set<std::string>{"summary.json", "trajectory.csv"}));
  EXPECT_EQ(read(target / "summary.json"), read(target / "trajectory.csv"));  // one run's files
}

}  // namespace
}  // namespace ascent
