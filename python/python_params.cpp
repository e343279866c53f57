#include "python/python_params.h"

#include <cmath>

namespace py = pybind11;

namespace bendrt {

namespace {

enum class Kind { Bool, Int, Float, String, Other };

Kind KindOf(py::handle v) {
    if (PyBool_Check(v.ptr())) return Kind::Bool;
    if (py::isinstance<py::str>(v)) return Kind::String;
    const std::string type = py::str(py::type::of(v).attr("__name__"));
    if (type == "bool_") return Kind::Bool;  // numpy's
    if (PyLong_Check(v.ptr()) || (PyIndex_Check(v.ptr()) && !PyFloat_Check(v.ptr()))) return Kind::Int;
    if (PyFloat_Check(v.ptr()) || PyNumber_Check(v.ptr())) return Kind::Float;
    return Kind::Other;
}

}  // namespace

ParsedParameter ParameterFromPython(const std::string &name, py::handle value, const FileLoc &loc, const std::string &type) {
    ParsedParameter p;
    p.name = name;
    p.loc = loc;
    std::vector<py::handle> items;
    py::object list;  // keeps a converted sequence alive
    if (py::isinstance<py::str>(value) || (!py::isinstance<py::sequence>(value) && !py::hasattr(value, "tolist"))) {
        items.push_back(value);
    } else {
        list = py::hasattr(value, "tolist") ? value.attr("tolist")() : py::reinterpret_borrow<py::object>(value);
        if (!py::isinstance<py::list>(list) && !py::isinstance<py::tuple>(list)) list = py::list(list);
        if (py::isinstance<py::str>(list) || !py::isinstance<py::sequence>(list)) items.push_back(list);
        else
            for (py::handle h : list) items.push_back(h);
    }
    if (items.empty()) throw UserError(loc, "\"" + name + "\": an empty list is not a parameter value");
    Kind kind = KindOf(items[0]);
    for (py::handle h : items) {
        Kind k = KindOf(h);
        if (k == Kind::Int && kind == Kind::Float) continue;
        if (k == Kind::Float && kind == Kind::Int) kind = Kind::Float;
        else if (k != kind) kind = Kind::Other;
    }
    if (!type.empty()) {
        if (type == "bool") kind = kind == Kind::Bool ? Kind::Bool : Kind::Other;
        else if (type == "string" || type == "texture") kind = kind == Kind::String ? Kind::String : Kind::Other;
        else if (kind == Kind::Int || kind == Kind::Float) kind = Kind::Float;
        else kind = Kind::Other;
        if (kind == Kind::Other)
            throw UserError(loc, "\"" + name + "\": a Python " + std::string(py::str(py::type::of(items[0]).attr("__name__"))) +
                                     " is not a value of type \"" + type + "\"");
    }
    switch (kind) {
        case Kind::Bool:
            p.type = type.empty() ? "bool" : type;
            for (py::handle h : items) p.bools.push_back(PyObject_IsTrue(h.ptr()) == 1);
            break;
        case Kind::String:
            p.type = type.empty() ? "string" : type;
            for (py::handle h : items) p.strings.push_back(h.cast<std::string>());
            break;
        case Kind::Int:
        case Kind::Float:
            p.type = !type.empty() ? type : kind == Kind::Int ? "number" : "float";
            for (py::handle h : items) {
                double d = py::reinterpret_borrow<py::object>(h).cast<double>();
                if (!std::isfinite(d)) throw UserError(loc, "\"" + name + "\": values must be finite");
                p.numbers.push_back(d);
            }
            break;
        case Kind::Other:
            throw UserError(loc, "\"" + name + "\": a Python " + std::string(py::str(py::type::of(items[0]).attr("__name__"))) +
                                     " is not a parameter value (a number, string or bool, or a list of one kind)");
    }
    return p;
}

EditEntity EditFromPython(py::handle edit, size_t index, PythonEditLocations *where) {
    EditEntity e;
    e.loc = where->Directive(index);
    auto t = edit.cast<py::tuple>();
    if (t.size() != 3) throw UserError(e.loc, "an edit is (operator, params, mask)");
    e.type = t[0].cast<std::string>();
    std::vector<ParsedParameter> params;
    size_t k = 0;
    for (auto [key, value] : t[1].cast<py::dict>()) {
        const std::string name = key.cast<std::string>();
        if (name == "mask") throw UserError(e.loc, "\"mask\": give the mask as the edit's mask, not as a parameter");
        params.push_back(ParameterFromPython(name, value, where->Parameter(index, k++, name)));
    }
    if (!t[2].is_none()) {
        ParsedParameter m;
        m.type = "string";
        m.name = "mask";
        m.loc = where->Parameter(index, k++, "mask");
        m.strings.push_back(t[2].cast<std::string>());
        params.push_back(std::move(m));
    }
    e.params = ParameterDictionary(std::move(params));
    return e;
}

py::object PythonValueOf(const ParsedParameter &p) {
    py::list l;
    if (p.type == "string" || p.type == "texture")
        for (const auto &s : p.strings) l.append(s);
    else if (p.type == "bool")
        for (bool b : p.bools) l.append(b);
    else
        for (double d : p.numbers) {
            const bool whole = p.type != "float" && d == std::floor(d) && std::abs(d) < 9e15;
            l.append(whole ? py::object(py::int_(int64_t(d))) : py::object(py::float_(d)));
        }
    if (l.size() == 1) return l[0];
    return l;
}

}  // namespace bendrt
