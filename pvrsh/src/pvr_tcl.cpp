// The pvr Tcl package's C++ half: what Tcl is slow at or cannot check as
// well (framing and decoding the wire protocol, RLE straight into a Tk photo,
// PNG files, JSON into Tcl values, TIN files). Commands live in ::pvr::wire; the session
// logic is Tcl (pvrsh/lib/pvr/session.tcl).
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "pvr/io/height_field.hpp"
#include "pvr/io/image_io.hpp"
#include "pvr/io/time_series.hpp"
#include "pvr/io/tin_writer.hpp"
#include "pvr/io/volume_readers.hpp"
#include "pvr/irregular/mesh/mesh_readers.hpp"
#include "pvr/net/messages.hpp"
#include "pvr/session/session_settings.hpp"
#include "pvr/session/tin_request.hpp"
#include "pvr/tin/tin_job.hpp"

// Last: tk.h brings Xlib's macros (Status, None, ...), which PVR's names must not meet.
#include <tcl.h>
#include <tk.h>

namespace {

using pvr::Frame;
using pvr::MessageType;

int error(Tcl_Interp* interp, const std::string& message, const char* code = "GENERIC") {
  Tcl_SetObjResult(interp, Tcl_NewStringObj(message.c_str(), -1));
  Tcl_SetErrorCode(interp, "PVR", code, nullptr);
  return TCL_ERROR;
}

int wrong_args(Tcl_Interp* interp, int objc, Tcl_Obj* const objv[], int keep, const char* usage) {
  Tcl_WrongNumArgs(interp, keep, objv, usage);
  (void)objc;
  return TCL_ERROR;
}

std::vector<std::uint8_t> bytes_of(Tcl_Obj* obj) {
  int n = 0;
  const unsigned char* p = Tcl_GetByteArrayFromObj(obj, &n);
  return {p, p + n};
}

Tcl_Obj* bytes_obj(const std::vector<std::uint8_t>& b) { return Tcl_NewByteArrayObj(b.data(), int(b.size())); }

std::string utf8_of(Tcl_Obj* obj) {
  Tcl_DString ds;
  Tcl_UtfToExternalDString(Tcl_GetEncoding(nullptr, "utf-8"), Tcl_GetString(obj), -1, &ds);
  std::string s(Tcl_DStringValue(&ds), std::size_t(Tcl_DStringLength(&ds)));
  Tcl_DStringFree(&ds);
  return s;
}

Tcl_Obj* string_obj(const std::string& utf8) {
  Tcl_DString ds;
  Tcl_ExternalToUtfDString(Tcl_GetEncoding(nullptr, "utf-8"), utf8.data(), int(utf8.size()), &ds);
  Tcl_Obj* o = Tcl_NewStringObj(Tcl_DStringValue(&ds), Tcl_DStringLength(&ds));
  Tcl_DStringFree(&ds);
  return o;
}

// A frame as a Tcl list: {TYPE request_id flags payload}.
Tcl_Obj* frame_obj(const Frame& f) {
  Tcl_Obj* items[4] = {Tcl_NewStringObj(pvr::to_string(f.type).c_str(), -1), Tcl_NewWideIntObj(f.request_id),
                       Tcl_NewWideIntObj(f.flags), bytes_obj(f.payload)};
  return Tcl_NewListObj(4, items);
}

int type_from(Tcl_Interp* interp, Tcl_Obj* obj, MessageType& out) {
  const std::string name = Tcl_GetString(obj);
  for (std::uint16_t v = 1; v <= 13; ++v) {
    if (pvr::to_string(MessageType(v)) == name) {
      out = MessageType(v);
      return TCL_OK;
    }
  }
  return error(
      interp,
      "bad message type \"" + name +
          "\": must be HELLO, AUTH, OPEN, SET, RENDER, IMAGE, STATUS, PERF, ERROR, CLOSE, BYE, TIN, or TIN_PART");
}

// ---- decoders: ::pvr::wire::decoder ?limit? -> a command with feed / finish
struct DecoderState {
  pvr::FrameDecoder decoder;
};

int decoder_command(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* state = static_cast<DecoderState*>(data);
  static const char* methods[] = {"feed", "finish", nullptr};
  int which = 0;
  if (objc < 2) return wrong_args(interp, objc, objv, 1, "feed bytes | finish");
  if (Tcl_GetIndexFromObj(interp, objv[1], methods, "method", 0, &which) != TCL_OK) return TCL_ERROR;
  if (which == 0) {
    if (objc != 3) return wrong_args(interp, objc, objv, 2, "bytes");
    int n = 0;
    const unsigned char* p = Tcl_GetByteArrayFromObj(objv[2], &n);
    state->decoder.feed(p, std::size_t(n));
  } else {
    if (objc != 2) return wrong_args(interp, objc, objv, 2, "");
    state->decoder.finish();
  }
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  while (auto f = state->decoder.next()) Tcl_ListObjAppendElement(interp, list, frame_obj(*f));
  if (state->decoder.failed()) {
    Tcl_DecrRefCount(list);
    return error(interp, "PVR protocol error: " + state->decoder.error_message(), "PROTOCOL");
  }
  Tcl_SetObjResult(interp, list);
  return TCL_OK;
}

void delete_decoder(ClientData data) { delete static_cast<DecoderState*>(data); }

int new_decoder(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  Tcl_WideInt limit = Tcl_WideInt(pvr::kDefaultPayloadLimit);
  if (objc > 2) return wrong_args(interp, objc, objv, 1, "?limit?");
  if (objc == 2 && (Tcl_GetWideIntFromObj(interp, objv[1], &limit) != TCL_OK || limit < 0)) {
    return error(interp,
                 "decoder: expected a non-negative byte limit but got \"" + std::string(Tcl_GetString(objv[1])) + "\"");
  }
  static int counter = 0;
  const std::string name = "::pvr::wire::decoder" + std::to_string(++counter);
  auto* state = new DecoderState{pvr::FrameDecoder(std::uint64_t(limit))};
  Tcl_CreateObjCommand(interp, name.c_str(), decoder_command, state, delete_decoder);
  Tcl_SetObjResult(interp, Tcl_NewStringObj(name.c_str(), -1));
  return TCL_OK;
}

// ::pvr::wire::frame TYPE request_id flags payload -> bytes
int frame_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 5) return wrong_args(interp, objc, objv, 1, "type request_id flags payload");
  MessageType type = MessageType::Bye;
  Tcl_WideInt id = 0, flags = 0;
  if (type_from(interp, objv[1], type) != TCL_OK || Tcl_GetWideIntFromObj(interp, objv[2], &id) != TCL_OK ||
      Tcl_GetWideIntFromObj(interp, objv[3], &flags) != TCL_OK) {
    return TCL_ERROR;
  }
  Frame f = pvr::make_frame(type, std::uint32_t(id), bytes_of(objv[4]));
  f.flags = std::uint32_t(flags);
  Tcl_SetObjResult(interp, bytes_obj(pvr::encode_frame(f)));
  return TCL_OK;
}

// Payload encoders: ::pvr::wire::encode KIND args...
int encode_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  static const char* kinds[] = {"hello", "text", "open", "set", "render", "tin", nullptr};
  int which = 0;
  if (objc < 2) return wrong_args(interp, objc, objv, 1, "kind ?arg ...?");
  if (Tcl_GetIndexFromObj(interp, objv[1], kinds, "kind", 0, &which) != TCL_OK) return TCL_ERROR;
  std::vector<std::uint8_t> out;
  if (which == 0) {  // hello lowest highest name
    int lo, hi;
    if (objc != 5) return wrong_args(interp, objc, objv, 2, "lowest highest name");
    if (Tcl_GetIntFromObj(interp, objv[2], &lo) != TCL_OK || Tcl_GetIntFromObj(interp, objv[3], &hi) != TCL_OK)
      return TCL_ERROR;
    out = pvr::encode_hello({std::uint16_t(lo), std::uint16_t(hi), utf8_of(objv[4])});
  } else if (which == 1) {
    if (objc != 3) return wrong_args(interp, objc, objv, 2, "string");
    out = pvr::encode_text(utf8_of(objv[2]));
  } else if (which == 2) {
    int ranks;
    if (objc != 4) return wrong_args(interp, objc, objv, 2, "ranks dataset");
    if (Tcl_GetIntFromObj(interp, objv[2], &ranks) != TCL_OK) return TCL_ERROR;
    out = pvr::encode_open({std::uint32_t(ranks), utf8_of(objv[3])});
  } else if (which == 3 || which == 5) {  // set and tin: an option list
    int n = 0;
    Tcl_Obj** items = nullptr;
    if (objc != 3) return wrong_args(interp, objc, objv, 2, "optionValueList");
    if (Tcl_ListObjGetElements(interp, objv[2], &n, &items) != TCL_OK) return TCL_ERROR;
    if (n % 2)
      return error(interp,
                   "encode " + std::string(kinds[which]) + ": the option list must have an even number of elements");
    pvr::OptionList options;
    for (int i = 0; i < n; i += 2) options.emplace_back(utf8_of(items[i]), utf8_of(items[i + 1]));
    out = pvr::encode_set(options);
  } else {
    pvr::RenderMessage m;
    double v[5];
    int frames;
    if (objc < 8 || objc > 11)
      return wrong_args(interp, objc, objv, 2, "x y z start end frames ?time? ?path? ?translate?");
    for (int i = 0; i < 5; ++i) {
      if (Tcl_GetDoubleFromObj(interp, objv[2 + i], &v[i]) != TCL_OK) return TCL_ERROR;
    }
    if (Tcl_GetIntFromObj(interp, objv[7], &frames) != TCL_OK) return TCL_ERROR;
    m.axis = {v[0], v[1], v[2]};
    m.start_degrees = v[3];
    m.end_degrees = v[4];
    m.frames = std::uint32_t(frames);
    if (objc > 8) m.time = Tcl_GetString(objv[8]);
    if (objc > 9) m.path = Tcl_GetString(objv[9]);
    if (objc > 10) m.translate = Tcl_GetString(objv[10]);
    out = pvr::encode_render(m);
  }
  Tcl_SetObjResult(interp, bytes_obj(out));
  return TCL_OK;
}

Frame frame_of(MessageType type, Tcl_Obj* payload) { return pvr::make_frame(type, 0, bytes_of(payload)); }

// Payload decoders: ::pvr::wire::decode text|error|hello PAYLOAD
int decode_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  static const char* kinds[] = {"text", "error", "hello", nullptr};
  int which = 0;
  if (objc != 3) return wrong_args(interp, objc, objv, 1, "kind payload");
  if (Tcl_GetIndexFromObj(interp, objv[1], kinds, "kind", 0, &which) != TCL_OK) return TCL_ERROR;
  try {
    if (which == 0) {
      Tcl_SetObjResult(interp, string_obj(pvr::decode_text(frame_of(MessageType::Perf, objv[2]))));
    } else if (which == 1) {
      const pvr::ErrorMessage e = pvr::decode_error(frame_of(MessageType::Error, objv[2]));
      Tcl_Obj* items[2] = {Tcl_NewWideIntObj(std::uint32_t(e.code)), string_obj(e.message)};
      Tcl_SetObjResult(interp, Tcl_NewListObj(2, items));
    } else {
      const pvr::HelloMessage h = pvr::decode_hello(frame_of(MessageType::Hello, objv[2]));
      Tcl_Obj* items[3] = {Tcl_NewIntObj(h.lowest), Tcl_NewIntObj(h.highest), string_obj(h.peer)};
      Tcl_SetObjResult(interp, Tcl_NewListObj(3, items));
    }
    return TCL_OK;
  } catch (const std::exception& e) {
    return error(interp, std::string("PVR protocol error: ") + e.what(), "PROTOCOL");
  }
}

// ---- images: ::pvr::wire::image info|rgb|photo|save PAYLOAD ?target?
bool g_tk_ready = false;

int image_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  static const char* methods[] = {"info", "rgb", "photo", "save", nullptr};
  int which = 0;
  if (objc < 3) return wrong_args(interp, objc, objv, 1, "info|rgb|photo|save payload ?target?");
  if (Tcl_GetIndexFromObj(interp, objv[1], methods, "method", 0, &which) != TCL_OK) return TCL_ERROR;
  if ((which <= 1 && objc != 3) || (which >= 2 && objc != 4)) {
    return wrong_args(interp, objc, objv, 2, which == 2 ? "payload photo" : which == 3 ? "payload file" : "payload");
  }
  try {
    const pvr::ImageMessage m = pvr::decode_image(frame_of(MessageType::Image, objv[2]));
    if (which == 0) {
      Tcl_Obj* items[5] = {Tcl_NewWideIntObj(m.frame), Tcl_NewWideIntObj(m.width), Tcl_NewWideIntObj(m.height),
                           Tcl_NewStringObj(m.encoding == pvr::ImageEncoding::RleRgb8 ? "rle" : "raw", -1),
                           Tcl_NewWideIntObj(Tcl_WideInt(m.pixels.size()))};
      Tcl_SetObjResult(interp, Tcl_NewListObj(5, items));
      return TCL_OK;
    }
    const std::vector<std::uint8_t> rgb = pvr::image_rgb8(m);
    if (which == 1) {
      Tcl_SetObjResult(interp, bytes_obj(rgb));
    } else if (which == 2) {
      if (!g_tk_ready) {
        if (!Tcl_PkgPresent(interp, "Tk", "8.6", 0))
          return error(interp, "image photo: Tk is not loaded (run pvrsh with a display)");
        if (!Tk_InitStubs(interp, "8.6", 0)) return TCL_ERROR;
        g_tk_ready = true;
      }
      Tk_PhotoHandle photo = Tk_FindPhoto(interp, Tcl_GetString(objv[3]));
      if (!photo)
        return error(interp, "image photo: \"" + std::string(Tcl_GetString(objv[3])) + "\" is not a photo image");
      Tk_PhotoImageBlock block;
      block.pixelPtr = const_cast<unsigned char*>(rgb.data());
      block.width = int(m.width);
      block.height = int(m.height);
      block.pitch = int(m.width) * 3;
      block.pixelSize = 3;
      block.offset[0] = 0;
      block.offset[1] = 1;
      block.offset[2] = 2;
      block.offset[3] = 3;  // no alpha: an offset past the pixel
      if (Tk_PhotoSetSize(interp, photo, block.width, block.height) != TCL_OK) return TCL_ERROR;
      if (Tk_PhotoPutBlock(interp, photo, &block, 0, 0, block.width, block.height, TK_PHOTO_COMPOSITE_SET) != TCL_OK) {
        return TCL_ERROR;
      }
    } else {
      pvr::write_rgb8_image(Tcl_GetString(objv[3]), int(m.width), int(m.height), rgb);
    }
    return TCL_OK;
  } catch (const pvr::ProtocolFailure& e) {
    return error(interp, std::string("PVR protocol error: ") + e.what(), "PROTOCOL");
  } catch (const std::exception& e) {
    return error(interp, e.what());
  }
}

// ---- TINs streamed by pvrd: ::pvr::wire::tin_writer PATH GEOREF LEVELS -> a
// command taking `part PAYLOAD` (TIN_PART payloads, in order) and `close`. It
// writes each level with `pvr tin`'s own writer (PATH_e<E>.ext when LEVELS > 1;
// no file for an empty PATH), so the files are the same byte for byte, and
// checks that the parts follow each other.
struct TinWriterState {
  std::string path;
  bool georef = false, hierarchy = false;
  std::int64_t level = -1;
  std::uint64_t vertices = 0, triangles = 0;  // of the level so far
  std::unique_ptr<pvr::TinWriter> writer;
};

int tin_writer_command(ClientData data, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  auto* state = static_cast<TinWriterState*>(data);
  static const char* methods[] = {"part", "close", nullptr};
  int which = 0;
  if (objc < 2) return wrong_args(interp, objc, objv, 1, "part payload | close");
  if (Tcl_GetIndexFromObj(interp, objv[1], methods, "method", 0, &which) != TCL_OK) return TCL_ERROR;
  try {
    if (which == 1) {
      if (objc != 2) return wrong_args(interp, objc, objv, 2, "");
      if (state->writer) state->writer->close();
      state->writer.reset();
      return TCL_OK;
    }
    if (objc != 3) return wrong_args(interp, objc, objv, 2, "payload");
    const pvr::TinPartMessage m = pvr::decode_tin_part(frame_of(MessageType::TinPart, objv[2]));
    if (std::int64_t(m.level) != state->level) {
      if (std::int64_t(m.level) != state->level + 1 || m.first_vertex != 0) {
        throw pvr::ProtocolFailure(
            pvr::ProtocolError::MalformedPayload,
            "TIN_PART payload: level " + std::to_string(m.level) + " after level " + std::to_string(state->level));
      }
      if (state->writer) state->writer->close();
      state->writer.reset();
      state->level = m.level;
      state->vertices = state->triangles = 0;
      if (!state->path.empty()) {
        const std::string out = state->hierarchy ? pvr::hierarchy_path(state->path, m.epsilon) : state->path;
        state->writer =
            std::make_unique<pvr::TinWriter>(out, pvr::TinGrid{m.description, m.x0, m.y0, m.dx, m.dy}, state->georef);
      }
    }
    if (m.first_vertex != state->vertices) {
      throw pvr::ProtocolFailure(pvr::ProtocolError::MalformedPayload, "TIN_PART payload: its vertices start at " +
                                                                           std::to_string(m.first_vertex) + ", after " +
                                                                           std::to_string(state->vertices));
    }
    for (const auto& v : m.vertices) {
      if (state->writer) state->writer->add_vertex({v.column, v.row}, v.height);
    }
    state->vertices += m.vertices.size();
    for (const auto& t : m.triangles) {
      if (state->writer) state->writer->add_indexed_triangle(t[0], t[1], t[2]);
    }
    state->triangles += m.triangles.size();
    Tcl_Obj* items[3] = {Tcl_NewWideIntObj(m.level), Tcl_NewDoubleObj(m.epsilon),
                         Tcl_NewWideIntObj(Tcl_WideInt(state->triangles))};
    Tcl_SetObjResult(interp, Tcl_NewListObj(3, items));
    return TCL_OK;
  } catch (const pvr::ProtocolFailure& e) {
    return error(interp, std::string("PVR protocol error: ") + e.what(), "PROTOCOL");
  } catch (const std::exception& e) {
    return error(interp, e.what());
  }
}

void delete_tin_writer(ClientData data) { delete static_cast<TinWriterState*>(data); }

int new_tin_writer(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  int georef = 0, levels = 1;
  if (objc != 4) return wrong_args(interp, objc, objv, 1, "path georef levels");
  if (Tcl_GetBooleanFromObj(interp, objv[2], &georef) != TCL_OK ||
      Tcl_GetIntFromObj(interp, objv[3], &levels) != TCL_OK) {
    return TCL_ERROR;
  }
  auto state = std::make_unique<TinWriterState>();
  state->path = utf8_of(objv[1]);
  state->georef = georef != 0;
  state->hierarchy = levels > 1;
  static int counter = 0;
  const std::string name = "::pvr::wire::tin_writer" + std::to_string(++counter);
  Tcl_CreateObjCommand(interp, name.c_str(), tin_writer_command, state.release(), delete_tin_writer);
  Tcl_SetObjResult(interp, Tcl_NewStringObj(name.c_str(), -1));
  return TCL_OK;
}

// ---- JSON (the server's STATUS and PERF answers) as Tcl values: objects are
// dicts, arrays lists, true/false 1/0, null the empty string.
Tcl_Obj* json_obj(const nlohmann::json& j) {
  if (j.is_object()) {
    Tcl_Obj* d = Tcl_NewDictObj();
    for (auto it = j.begin(); it != j.end(); ++it)
      Tcl_DictObjPut(nullptr, d, string_obj(it.key()), json_obj(it.value()));
    return d;
  }
  if (j.is_array()) {
    Tcl_Obj* l = Tcl_NewListObj(0, nullptr);
    for (const auto& v : j) Tcl_ListObjAppendElement(nullptr, l, json_obj(v));
    return l;
  }
  if (j.is_boolean()) return Tcl_NewIntObj(j.get<bool>() ? 1 : 0);
  if (j.is_number_integer()) return Tcl_NewWideIntObj(j.get<Tcl_WideInt>());
  if (j.is_number()) return Tcl_NewDoubleObj(j.get<double>());
  if (j.is_string()) return string_obj(j.get<std::string>());
  return Tcl_NewObj();
}

int json_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 2) return wrong_args(interp, objc, objv, 1, "json");
  try {
    Tcl_SetObjResult(interp, json_obj(nlohmann::json::parse(utf8_of(objv[1]))));
    return TCL_OK;
  } catch (const std::exception& e) {
    return error(interp, std::string("bad JSON: ") + e.what());
  }
}

// ::pvr::wire::set_options -> {name help name help ...}: what `set` takes,
// from the same table pvrd checks against.
int set_options_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 1) return wrong_args(interp, objc, objv, 1, "");
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  for (const pvr::SessionOption& o : pvr::session_options()) {
    Tcl_ListObjAppendElement(interp, list, Tcl_NewStringObj(o.name, -1));
    Tcl_ListObjAppendElement(interp, list, Tcl_NewStringObj(o.help, -1));
  }
  Tcl_SetObjResult(interp, list);
  return TCL_OK;
}

const char* kind_name(pvr::KnobKind kind) {
  switch (kind) {
    case pvr::KnobKind::Real: return "real";
    case pvr::KnobKind::Integer: return "integer";
    case pvr::KnobKind::Choice: return "choice";
    case pvr::KnobKind::Boolean: return "boolean";
    case pvr::KnobKind::Text: return "text";
    case pvr::KnobKind::Other: break;
  }
  return "other";
}

template <class S>
void append_knob(Tcl_Interp* interp, Tcl_Obj* list, const pvr::Knob<S>& k, bool to_pvrd) {
  Tcl_Obj* choices = Tcl_NewListObj(0, nullptr);
  for (const std::string& c : k.choices) Tcl_ListObjAppendElement(interp, choices, Tcl_NewStringObj(c.c_str(), -1));
  Tcl_Obj* spec[] = {Tcl_NewStringObj(kind_name(k.kind), -1), choices, Tcl_NewBooleanObj(to_pvrd),
                     Tcl_NewStringObj(k.expected.c_str(), -1), Tcl_NewStringObj(k.help.c_str(), -1)};
  Tcl_ListObjAppendElement(interp, list, Tcl_NewStringObj(k.option(true).c_str(), -1));
  Tcl_ListObjAppendElement(interp, list, Tcl_NewListObj(5, spec));
}

// ::pvr::wire::tin_options -> {name {kind choices to_pvrd expected help} ...}:
// what `tin` takes, in its table's order, from the table pvrd's TIN requests
// are read with (-out and -georef, which pvrsh takes itself, marked as not sent).
int tin_options_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 1) return wrong_args(interp, objc, objv, 1, "");
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  for (const auto& k : pvr::tin_knobs().knobs())
    if (k.in(pvr::kSession)) append_knob(interp, list, k, !pvr::tin_knob_is_pvrsh_side(k.name));
  Tcl_SetObjResult(interp, list);
  return TCL_OK;
}

template <class Data>
Tcl_Obj* format_list(Tcl_Interp* interp, const pvr::FormatRegistry<Data>& registry) {
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  for (const pvr::Format<Data>& f : registry.formats()) {
    Tcl_Obj* extensions = Tcl_NewListObj(0, nullptr);
    for (const std::string& e : f.extensions)
      Tcl_ListObjAppendElement(interp, extensions, Tcl_NewStringObj(e.c_str(), -1));
    Tcl_Obj* row[] = {Tcl_NewStringObj(f.name.c_str(), -1), extensions, Tcl_NewStringObj(f.help.c_str(), -1)};
    Tcl_ListObjAppendElement(interp, list, Tcl_NewListObj(3, row));
  }
  return list;
}

// ::pvr::wire::formats volume|mesh|dem|tf -> {{name extensions help} ...}: the
// rows of the registry the renderer reads that kind of data with.
int formats_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 2) return wrong_args(interp, objc, objv, 1, "kind");
  static const char* kinds[] = {"volume", "mesh", "dem", "tf", nullptr};
  int which = 0;
  if (Tcl_GetIndexFromObj(interp, objv[1], kinds, "kind", 0, &which) != TCL_OK) return TCL_ERROR;
  Tcl_Obj* list = which == 0   ? format_list(interp, pvr::volume_formats())
                  : which == 1 ? format_list(interp, pvr::mesh_formats())
                  : which == 2 ? format_list(interp, pvr::dem_formats())
                               : format_list(interp, pvr::transfer_function_formats());
  Tcl_SetObjResult(interp, list);
  return TCL_OK;
}

// ::pvr::wire::dataset_kind PATH -> DEM, mesh, volume, or "volume or mesh" (a
// legacy .vtk this machine cannot read: its header decides, where the renderer is).
int dataset_kind_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 2) return wrong_args(interp, objc, objv, 1, "path");
  std::string path = Tcl_GetString(objv[1]);
  // A time series is of its first step's kind (when it can be read here).
  if (pvr::is_time_series(path)) {
    try {
      path = pvr::read_time_series(path).steps.front().files.front();
    } catch (const pvr::Error&) {
      Tcl_SetObjResult(interp, Tcl_NewStringObj("volume or mesh", -1));
      return TCL_OK;
    }
  }
  std::string kind = "volume";
  if (pvr::dem_formats().owns(path)) {
    kind = "DEM";
  } else if (const auto* mesh = pvr::mesh_formats().find(path)) {
    std::error_code ec;
    if (!mesh->owns) kind = "mesh";
    else if (!std::filesystem::is_regular_file(path, ec)) kind = "volume or mesh";
    else kind = mesh->owns(path) ? "mesh" : "volume";
  }
  Tcl_SetObjResult(interp, Tcl_NewStringObj(kind.c_str(), -1));
  return TCL_OK;
}

// ::pvr::wire::series_steps PATH -> {{step time} ...} of a time series read
// here (the GUI's time slider), {} for one dataset; an error for a bad series.
int series_steps_command(ClientData, Tcl_Interp* interp, int objc, Tcl_Obj* const objv[]) {
  if (objc != 2) return wrong_args(interp, objc, objv, 1, "path");
  const std::string path = Tcl_GetString(objv[1]);
  Tcl_Obj* list = Tcl_NewListObj(0, nullptr);
  if (pvr::is_time_series(path)) {
    try {
      const pvr::TimeSeries series = pvr::read_time_series(path);
      for (std::size_t i = 0; i < series.steps.size(); ++i) {
        Tcl_Obj* pair[2] = {Tcl_NewWideIntObj(Tcl_WideInt(i)), Tcl_NewDoubleObj(series.steps[i].time)};
        Tcl_ListObjAppendElement(interp, list, Tcl_NewListObj(2, pair));
      }
    } catch (const pvr::Error& e) {
      Tcl_DecrRefCount(list);
      Tcl_SetObjResult(interp, Tcl_NewStringObj(e.what(), -1));
      return TCL_ERROR;
    }
  }
  Tcl_SetObjResult(interp, list);
  return TCL_OK;
}

}  // namespace

extern "C" int Pvrtcl_Init(Tcl_Interp* interp) {
  if (!Tcl_InitStubs(interp, "8.6", 0)) return TCL_ERROR;
  Tcl_CreateNamespace(interp, "::pvr::wire", nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::decoder", new_decoder, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::frame", frame_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::encode", encode_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::decode", decode_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::image", image_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::json", json_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::set_options", set_options_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::tin_options", tin_options_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::formats", formats_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::dataset_kind", dataset_kind_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::series_steps", series_steps_command, nullptr, nullptr);
  Tcl_CreateObjCommand(interp, "::pvr::wire::tin_writer", new_tin_writer, nullptr, nullptr);
  // The protocol version the HELLO offers, from the one constant (net/frame.hpp).
  Tcl_SetVar2Ex(interp, "::pvr::wire::protocol_version", nullptr, Tcl_NewIntObj(pvr::kProtocolVersion), 0);
  return Tcl_PkgProvide(interp, "pvrwire", "1.0");
}
