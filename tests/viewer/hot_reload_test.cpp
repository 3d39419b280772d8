// ModelWatcher: which file changes count, and what a reload reports.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "host/viewer/hot_reload.hpp"

namespace hf::viewer {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_sphere = "-- bbox: 5.5\n"
                                 "my_model(x[3], a[1])\n"
                                 "{\n"
                                 "  array centre[3];\n"
                                 "  centre = [0, 0, 0];\n"
                                 "  my_model = hfSphere(x, centre, 5);\n"
                                 "}\n";
constexpr const char* k_smaller = "-- bbox: 4\n"
                                  "my_model(x[3], a[1])\n"
                                  "{\n"
                                  "  array centre[3];\n"
                                  "  centre = [0, 0, 0];\n"
                                  "  my_model = hfSphere(x, centre, 3);\n"
                                  "}\n";
constexpr const char* k_broken = "my_model(x[3], a[1])\n"
                                 "{\n"
                                 "  my_model = hfSphere(x);\n"
                                 "}\n";

/// A fresh folder for one test, removed at the end.
class HotReload : public ::testing::Test {
  protected:
    void SetUp() override {
        folder_ = fs::temp_directory_path() /
                  ("hfsketch_hot_reload_" +
                   std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
                   ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(folder_);
        fs::create_directories(folder_);
        path_ = (folder_ / "model.hf").string();
    }
    void TearDown() override { fs::remove_all(folder_); }

    /// Writes `text` to a temporary file renamed over the model, as editors save.
    void save(const std::string& text) const {
        const fs::path temporary = folder_ / "model.tmp";
        std::ofstream(temporary) << text;
        fs::rename(temporary, path_);
    }

    fs::path folder_;
    std::string path_;
};

TEST_F(HotReload, FirstLoadCompiles) {
    save(k_sphere);
    ModelWatcher watcher(path_, CompileOptions{});
    const ModelLoad load = watcher.load();
    EXPECT_EQ(load.read_error, "");
    EXPECT_EQ(load.diagnostics, "");
    ASSERT_TRUE(load.model.has_value());
    EXPECT_FALSE(load.model->glsl.empty());
    ASSERT_TRUE(load.model->info.bbox.has_value());
    EXPECT_EQ(load.model->info.bbox->max[0], 5.5);
}

TEST_F(HotReload, NothingChangedNothingToDo) {
    save(k_sphere);
    ModelWatcher watcher(path_, CompileOptions{});
    watcher.load();
    EXPECT_FALSE(watcher.poll().has_value());
    // A new file with the same text (a save without edits) is no change either.
    save(k_sphere);
    EXPECT_FALSE(watcher.poll().has_value());
}

TEST_F(HotReload, GoodBrokenGoodEdits) {
    save(k_sphere);
    ModelWatcher watcher(path_, CompileOptions{});
    watcher.load();

    save(k_smaller);
    std::optional<ModelLoad> load = watcher.poll();
    ASSERT_TRUE(load.has_value());
    ASSERT_TRUE(load->model.has_value());
    EXPECT_EQ(load->model->info.bbox->max[0], 4.0);
    EXPECT_FALSE(watcher.poll().has_value());

    save(k_broken);
    load = watcher.poll();
    ASSERT_TRUE(load.has_value());
    EXPECT_FALSE(load->model.has_value());
    EXPECT_EQ(load->read_error, "");
    EXPECT_EQ(load->diagnostics, path_ +
                                     ":3:14: error: hfSphere takes 3 arguments but 1 were given\n"
                                     "    my_model = hfSphere(x);\n"
                                     "               ^\n");
    EXPECT_FALSE(watcher.poll().has_value());

    save(k_sphere);
    load = watcher.poll();
    ASSERT_TRUE(load.has_value());
    EXPECT_TRUE(load->model.has_value());
}

TEST_F(HotReload, AMissingFileIsWaitedFor) {
    save(k_sphere);
    ModelWatcher watcher(path_, CompileOptions{});
    watcher.load();
    fs::remove(path_);
    EXPECT_FALSE(watcher.poll().has_value());
    save(k_smaller);
    const std::optional<ModelLoad> load = watcher.poll();
    ASSERT_TRUE(load.has_value());
    EXPECT_TRUE(load->model.has_value());
}

TEST_F(HotReload, AnUnreadableFileAtStartSaysWhy) {
    ModelWatcher watcher(path_, CompileOptions{});
    const ModelLoad load = watcher.load();
    EXPECT_FALSE(load.model.has_value());
    EXPECT_EQ(load.read_error, "cannot open model file '" + path_ + "': No such file or directory");
}

TEST_F(HotReload, TheObjectOptionIsKept) {
    save("first(x[3], a[1]) { array c[3]; c = [0, 0, 0]; first = hfSphere(x, c, 1); }\n"
         "second(x[3], a[1]) { array c[3]; c = [0, 0, 0]; second = hfSphere(x, c, 2); }\n");
    CompileOptions options;
    options.object = "second";
    ModelWatcher watcher(path_, options);
    const ModelLoad load = watcher.load();
    ASSERT_TRUE(load.model.has_value());
    EXPECT_EQ(load.model->info.object, "second");
}

} // namespace
} // namespace hf::viewer
