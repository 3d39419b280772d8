#include "host/viewer/hot_reload.hpp"

#include <sys/stat.h>

namespace hf::viewer {

ModelWatcher::ModelWatcher(std::string path, CompileOptions options)
    : path_(std::move(path)), options_(std::move(options)) {
    options_.emit_glsl = true;
}

std::optional<ModelWatcher::Stamp> ModelWatcher::stamp() const {
    struct stat status {};
    if (::stat(path_.c_str(), &status) != 0) {
        return std::nullopt;
    }
    Stamp stamp;
    stamp.device = static_cast<unsigned long long>(status.st_dev);
    stamp.inode = static_cast<unsigned long long>(status.st_ino);
    stamp.size = static_cast<long long>(status.st_size);
    stamp.modified_ns = static_cast<long long>(status.st_mtim.tv_sec) * 1000000000LL +
                        static_cast<long long>(status.st_mtim.tv_nsec);
    return stamp;
}

ModelLoad ModelWatcher::load() {
    // The stamp before the read: a write that lands during the read changes the stamp again,
    // and the next poll reads the file once more.
    last_stamp_ = stamp();
    ModelLoad result;
    std::string error;
    const std::optional<SourceFile> source = read_source_file(path_, error);
    if (!source) {
        last_text_.reset();
        result.read_error = error;
        return result;
    }
    last_text_ = source->text;
    CompileResult model = compile(*source, options_);
    result.diagnostics = format_diagnostics(*source, model.diagnostics);
    if (model.ok) {
        result.model = std::move(model);
    }
    return result;
}

std::optional<ModelLoad> ModelWatcher::poll() {
    const std::optional<Stamp> now = stamp();
    if (!now || now == last_stamp_) {
        return std::nullopt;
    }
    std::string error;
    const std::optional<SourceFile> source = read_source_file(path_, error);
    if (source && last_text_ && source->text == *last_text_) {
        last_stamp_ = now;
        return std::nullopt;
    }
    return load();
}

} // namespace hf::viewer
