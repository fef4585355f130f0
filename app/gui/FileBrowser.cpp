#include "FileBrowser.h"

#include <imgui.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <system_error>

#include "GuiApp.h"
#include "GuiKeys.h"
#include "scene/AtomicFile.h"
#include "scene/JsonReader.h"

namespace pivot::app {

namespace {

// A huge folder is listed in part: the popup must stay quick to draw.
constexpr std::size_t kMostEntries = 2000;

}  // namespace

void FileBrowser::start(Request request) {
  request_ = std::move(request);
  std::error_code ec;
  folder_ = std::filesystem::absolute(
      request_.folder.empty() ? std::filesystem::current_path(ec) : request_.folder, ec);
  setName(request_.name);
  choosing_ = opening_ = true;
  replacing_.reset();
  list();
}

void FileBrowser::setName(const std::string& name) {
  std::fill(name_.begin(), name_.end(), '\0');
  std::strncpy(name_.data(), name.c_str(), name_.size() - 1);
}

void FileBrowser::list() {
  folders_.clear();
  files_.clear();
  error_.clear();
  std::error_code ec;
  std::filesystem::directory_iterator it(folder_, ec);
  if (ec) {
    error_ = "cannot read " + folder_.string() + ": " + ec.message();
    return;
  }
  for (; it != std::filesystem::directory_iterator() && !ec; it.increment(ec)) {
    if (folders_.size() + files_.size() >= kMostEntries) {
      error_ = "only the first " + std::to_string(kMostEntries) + " entries are listed";
      break;
    }
    const std::string name = it->path().filename().string();
    if (name.starts_with(".")) continue;  // hidden, and the partial files of atomic saves
    std::error_code kind;
    if (it->is_directory(kind))
      folders_.push_back(name);
    else if (!request_.folders &&
             (request_.extension.empty() || it->path().extension() == request_.extension))
      files_.push_back(name);
  }
  std::sort(folders_.begin(), folders_.end());
  std::sort(files_.begin(), files_.end());
}

std::filesystem::path FileBrowser::chosen() const {
  const std::filesystem::path typed(name_.data());
  if (typed.empty()) return folder_;
  return typed.is_absolute() ? typed : folder_ / typed;
}

std::optional<std::filesystem::path> FileBrowser::draw(
    std::span<const std::filesystem::path> recent, std::map<std::string, WidgetRect>& widgets) {
  if (!choosing_) return std::nullopt;
  if (opening_) {
    ImGui::OpenPopup(request_.title.c_str());
    opening_ = false;
  }
  const ImGuiIO& io = ImGui::GetIO();
  ImGui::SetNextWindowSize(
      {std::min(640.0f, io.DisplaySize.x - 40.0f), std::min(480.0f, io.DisplaySize.y - 40.0f)},
      ImGuiCond_Appearing);
  ImGui::SetNextWindowPos({io.DisplaySize.x / 2, io.DisplaySize.y / 2}, ImGuiCond_Appearing,
                          {0.5f, 0.5f});
  if (!ImGui::BeginPopupModal(request_.title.c_str(), nullptr, ImGuiWindowFlags_NoSavedSettings)) {
    choosing_ = false;  // closed from outside
    return std::nullopt;
  }
  std::optional<std::filesystem::path> result;
  bool cancel = ImGui::IsKeyPressed(keys::kEscape, false);

  if (recordedButton("Up", widgets) && folder_.has_parent_path() &&
      folder_ != folder_.root_path()) {
    folder_ = folder_.parent_path();
    list();
  }
  ImGui::SameLine();
  ImGui::TextWrapped("%s", folder_.string().c_str());
  if (!error_.empty()) ImGui::TextColored({0.9f, 0.2f, 0.2f, 1}, "%s", error_.c_str());

  // The name field and the buttons, and the question about replacing a file when it is asked.
  const float footer = (replacing_ ? 3.7f : 2.6f) * ImGui::GetFrameHeightWithSpacing();
  const bool showRecent = !request_.folders && !recent.empty();
  const float height = ImGui::GetContentRegionAvail().y - footer;
  if (ImGui::BeginListBox("##entries", {-1, showRecent ? height * 0.7f : height})) {
    std::optional<std::filesystem::path> enter;
    for (const std::string& f : folders_)
      if (ImGui::Selectable((f + "/").c_str())) enter = folder_ / f;
    for (const std::string& f : files_) {
      const bool picked = f == name_.data();
      if (ImGui::Selectable(f.c_str(), picked, ImGuiSelectableFlags_AllowDoubleClick)) {
        setName(f);
        if (ImGui::IsMouseDoubleClicked(0)) result = chosen();
      }
    }
    ImGui::EndListBox();
    if (enter) {
      folder_ = *enter;
      list();
    }
  }
  if (showRecent) {
    ImGui::TextDisabled("recent");
    if (ImGui::BeginListBox("##recent",
                            {-1, height * 0.3f - ImGui::GetTextLineHeightWithSpacing()})) {
      for (const std::filesystem::path& r : recent)
        if (ImGui::Selectable(r.string().c_str())) {
          folder_ = r.parent_path();
          setName(r.filename().string());
          list();
        }
      ImGui::EndListBox();
    }
  }

  ImGui::SetNextItemWidth(-1);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const char* hintText =
      request_.folders ? "a folder inside this one, or empty for this one" : "file name, or a path";
  if (ImGui::InputTextWithHint("##name", hintText, name_.data(), name_.size(),
                               ImGuiInputTextFlags_EnterReturnsTrue))
    result = chosen();
  if (recordedButton(request_.confirm.c_str(), widgets)) result = chosen();
  ImGui::SameLine();
  if (recordedButton("Cancel##browser", widgets)) cancel = true;
  if (result && request_.folders) {
    std::error_code ec;
    if (!std::filesystem::is_directory(*result, ec)) {
      error_ = result->string() + " is not a folder";
      result.reset();
    }
  } else if (std::error_code ec; result && std::filesystem::is_directory(*result, ec)) {
    folder_ = *result;  // a folder typed or chosen: go there
    setName("");
    list();
    result.reset();
  }
  if (result && request_.asksToReplace) {
    std::error_code ec;
    if (std::filesystem::exists(*result, ec)) {
      replacing_ = *result;  // asked below, from the next frame on
      result.reset();
    }
  }
  if (replacing_) {
    ImGui::TextColored({0.8f, 0.45f, 0.05f, 1}, "%s exists.", replacing_->filename().c_str());
    ImGui::SameLine();
    if (recordedButton("Replace", widgets)) {
      result = replacing_;
      replacing_.reset();
    }
    ImGui::SameLine();
    if (recordedButton("Keep it", widgets)) replacing_.reset();
  }
  if (result || cancel) {
    choosing_ = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
  return cancel ? std::nullopt : result;
}

void rememberFile(std::vector<std::filesystem::path>& recent, const std::filesystem::path& file,
                  std::size_t most) {
  std::error_code ec;
  const std::filesystem::path whole = std::filesystem::absolute(file, ec).lexically_normal();
  std::erase(recent, whole);
  recent.insert(recent.begin(), whole);
  if (recent.size() > most) recent.resize(most);
}

std::optional<std::filesystem::path> recentFilesPath() {
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg != nullptr && *xdg != '\0')
    return std::filesystem::path(xdg) / "pivot" / "recent.json";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::filesystem::path(home) / ".config" / "pivot" / "recent.json";
  return std::nullopt;
}

std::vector<std::filesystem::path> loadRecentFiles(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> out;
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) return out;
  try {
    const Json doc = parseJsonFile(file);
    if (!doc.is_object() || !doc.contains("recent") || !doc["recent"].is_array()) return out;
    for (const Json& f : doc["recent"])
      if (f.is_string() && out.size() < 10) out.emplace_back(f.get<std::string>());
  } catch (const InputError&) {
    // A broken list is forgotten, not fatal: it is only a convenience.
  }
  return out;
}

bool saveRecentFiles(const std::vector<std::filesystem::path>& recent,
                     const std::filesystem::path& file) {
  Json list = Json::array();
  for (const std::filesystem::path& f : recent) list.push_back(f.string());
  std::error_code ec;
  std::filesystem::create_directories(file.parent_path(), ec);
  try {
    writeFileAtomically(file,
                        Json({{"format", "pivot-recent/1"}, {"recent", list}}).dump(2) + "\n");
  } catch (const InputError&) {
    return false;
  }
  return true;
}

}  // namespace pivot::app
