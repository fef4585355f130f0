#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace pivot::app {

struct WidgetRect;

/// A file or folder chooser in an ImGui modal: the folder's sub-folders (click to enter) and
/// its files of one extension (click to pick, double click to choose), the recent files, a name
/// field (Enter chooses), Escape or Cancel gives up.
class FileBrowser {
 public:
  struct Request {
    std::string title;             ///< the popup's, and what is chosen for ("Open scene")
    std::string confirm;           ///< the button that chooses ("Open", "Save", "Choose")
    std::filesystem::path folder;  ///< where it starts
    std::string name;              ///< the file name suggested
    std::string extension;         ///< files listed (".json"); empty: every file
    bool folders = false;          ///< a folder is chosen, not a file
    bool asksToReplace = false;    ///< a file that exists is chosen once the user agrees
  };
  /// Starts choosing (the popup opens at the next draw).
  void start(Request request);
  /// Draws the popup while choosing; the chosen path once, when chosen. `recent` are listed
  /// for files; the buttons' rectangles go to `widgets` (for scripts).
  std::optional<std::filesystem::path> draw(std::span<const std::filesystem::path> recent,
                                            std::map<std::string, WidgetRect>& widgets);
  bool choosing() const { return choosing_; }
  const std::string& title() const { return request_.title; }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  void list();
  void setName(const std::string& name);
  std::filesystem::path chosen() const;

  Request request_;
  bool choosing_ = false, opening_ = false;
  std::filesystem::path folder_;
  std::vector<std::string> folders_, files_;
  std::string error_;                               ///< the folder cannot be read
  std::optional<std::filesystem::path> replacing_;  ///< chosen, exists: waiting for "Replace"
  std::vector<char> name_ = std::vector<char>(512, '\0');
};

/// The recent files, most recent first: `file` moved or added to the front, at most `most`.
void rememberFile(std::vector<std::filesystem::path>& recent, const std::filesystem::path& file,
                  std::size_t most = 10);

/// Where the desktop GUI keeps its recent files: $XDG_CONFIG_HOME/pivot/recent.json, else
/// ~/.config/pivot/recent.json; nothing without either variable.
std::optional<std::filesystem::path> recentFilesPath();
/// Reads the list (an empty one when the file is missing or not a list of names).
std::vector<std::filesystem::path> loadRecentFiles(const std::filesystem::path& file);
/// Writes it atomically, making the folder; false when it cannot.
bool saveRecentFiles(const std::vector<std::filesystem::path>& recent,
                     const std::filesystem::path& file);

}  // namespace pivot::app
