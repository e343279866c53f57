// What the Python module's C++ files share: bendrt.Error from UserError (with the parameter an
// edit's error names), the renderer's warnings as Python warnings, the scene object Python holds
// and its lock, and arrays made from bendrt's images.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "python/python_params.h"
#include "renderer/film/film.h"
#include "renderer/render/live_scene.h"

namespace bendrt {

// Raises bendrt.Error with the messages (and, for an edit, the parameter they name).
[[noreturn]] void RaiseUserError(const UserError &e, const PythonEditLocations *where = nullptr);

// Warnings of the C++ side (clamp counts, ignored parameters) become Python warnings once a call
// returns (Flush); the sink may be called from any thread. Installed when the module is imported.
class WarningQueue {
  public:
    WarningQueue();
    void Flush(const PythonEditLocations *where = nullptr);

  private:
    std::mutex mutex_;
    std::vector<std::string> lines_;
};
WarningQueue &Warnings();

// Runs f, turning UserError into bendrt.Error and queued warnings into Python warnings.
template <typename F> auto Guarded(F &&f, const PythonEditLocations *where = nullptr) {
    struct FlushAtExit {
        const PythonEditLocations *where;
        ~FlushAtExit() {
            if (!PyErr_Occurred()) Warnings().Flush(where);
        }
    } flush{where};
    try {
        return f();
    } catch (const UserError &e) {
        RaiseUserError(e, where);
    }
}

// What bendrt.load returns to Python: the live scene and its last render.
struct PyScene {
    std::unique_ptr<LiveScene> live;
    std::optional<RenderedImageFiles> last;
    RenderOptions lastOptions;
    std::mutex mutex;  // one change or render at a time, even from several Python threads
};

// The scene's lock, taken without the GIL: a thread that holds it may need the GIL (to raise, to
// check signals), so no thread may wait for it while holding the GIL.
std::unique_lock<std::mutex> Lock(PyScene &s);

// The editable data of a texture, as edited now or as loaded.
std::shared_ptr<const EditableData> DataOf(PyScene &s, const std::string &texture, bool edited);

// A film's pixels as an H x W x 3 array; w x h x channels floats as an H x W (x C) array.
pybind11::array_t<float> PixelsOf(const Film &film);
pybind11::array_t<float> ImageArray(int w, int h, int channels, const float *data);

// The scene class (scene_bindings.cpp): LiveScene, load, load_string.
void BindLiveScene(pybind11::module_ &m);

}  // namespace bendrt
