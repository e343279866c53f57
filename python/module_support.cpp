#include "python/module_support.h"

namespace py = pybind11;

namespace bendrt {

namespace {
py::object ErrorType() { return py::module_::import("bendrt._bendrt").attr("Error"); }
}  // namespace

[[noreturn]] void RaiseUserError(const UserError &e, const PythonEditLocations *where) {
    py::list messages;
    std::string text, parameter;
    for (const auto &m : e.Messages()) {
        std::string shown = m;
        if (where) shown = where->Describe(m, parameter.empty() ? &parameter : nullptr);
        messages.append(shown);
        text += (text.empty() ? "" : "\n") + shown;
    }
    py::object exc = ErrorType()(text.empty() ? std::string("error") : text);
    exc.attr("messages") = messages;
    exc.attr("parameter") = parameter.empty() ? py::object(py::none()) : py::object(py::str(parameter));
    PyErr_SetObject(ErrorType().ptr(), exc.ptr());
    throw py::error_already_set();
}

WarningQueue::WarningQueue() {
    SetDiagnosticSink([this](const std::string &line) {
        std::lock_guard<std::mutex> lock(mutex_);
        lines_.push_back(line);
    });
}

void WarningQueue::Flush(const PythonEditLocations *where) {
    std::vector<std::string> lines;
    {
        std::lock_guard<std::mutex> lock(mutex_);
        lines.swap(lines_);
    }
    if (lines.empty()) return;
    py::object warn = py::module_::import("warnings").attr("warn");
    py::object category = py::module_::import("bendrt._bendrt").attr("Warning");
    for (auto l : lines) {
        if (l.rfind("Warning: ", 0) == 0) l = l.substr(9);
        if (where) l = where->Describe(l, nullptr);
        warn(l, category, 3);
    }
}

WarningQueue &Warnings() {
    static WarningQueue *q = new WarningQueue;  // lives as long as the interpreter
    return *q;
}

std::unique_lock<std::mutex> Lock(PyScene &s) {
    std::unique_lock<std::mutex> lock(s.mutex, std::defer_lock);
    py::gil_scoped_release nogil;
    lock.lock();
    return lock;
}

std::shared_ptr<const EditableData> DataOf(PyScene &s, const std::string &texture, bool edited) {
    const TextureEditStack &st = s.live->EditStack(texture);
    return (edited ? st.Current() : st.base)->EditData();
}

py::array_t<float> PixelsOf(const Film &film) {
    const PixelBounds &b = film.Bounds();
    py::array_t<float> a({ssize_t(b.Height()), ssize_t(b.Width()), ssize_t(3)});
    float *out = a.mutable_data();
    std::vector<RGB> px = film.Pixels();
    for (size_t i = 0; i < px.size(); ++i)
        for (int c = 0; c < 3; ++c) out[i * 3 + c] = px[i][c];
    return a;
}

py::array_t<float> ImageArray(int w, int h, int channels, const float *data) {
    py::array_t<float> a(channels == 1 ? std::vector<ssize_t>{h, w} : std::vector<ssize_t>{h, w, channels});
    std::copy(data, data + size_t(w) * h * channels, a.mutable_data());
    return a;
}

}  // namespace bendrt
