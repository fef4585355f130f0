#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>

#include "Command.h"
#include "OptionChecks.h"
#include "SceneLoading.h"
#include "export/MotionTables.h"
#include "export/PlanCsv.h"
#include "export/RoadmapGraphMl.h"
#include "motion/MotionJson.h"
#include "plan/PlanJson.h"
#include "robot/RobotModel.h"
#include "scene/AtomicFile.h"
#include "scene/JsonReader.h"
#include "scene/SceneJson.h"
#include "trace/TraceJson.h"

namespace pivot::app {

namespace {

struct ExportArgs {
  std::string file;
  std::string out;
  long long events = -1;
};

int exportMotion(const Json& doc, const ExportArgs& args) {
  const Motion motion = parseMotion(doc, args.file);
  const RobotModel model = loadMotionRobot(
      motion, args.file,
      "beside the motion, in the folders above it, in the working directory and in the project",
      [&](const std::string& name) -> std::optional<std::filesystem::path> {
        auto path = findBeside(args.file, name);
        if (const std::filesystem::path inProject = findProjectFile(name);
            !path && std::filesystem::is_regular_file(inProject))
          path = inProject;
        return path;
      });
  MotionContacts contacts;
  try {
    contacts = motionContacts(model, motion);
  } catch (const InputError& e) {
    throw InputError(args.file + ": " + e.what() + " (robot " + model.source() + ")");
  }
  const std::filesystem::path dir(args.out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir))
    throw InputError(args.out + ": cannot make the folder" + (ec ? ": " + ec.message() : ""));
  const std::pair<const char*, std::string> tables[] = {
      {"frames.csv", motionFramesCsv(motion, contacts)},
      {"footsteps.csv", footstepsCsv(contacts)},
      {"support.csv", supportPolygonsCsv(motion, contacts)},
      {"events.csv", motionEventsCsv(motion)}};
  for (const auto& [name, text] : tables) writeFileAtomically(dir / name, text);
  std::cout << args.file << ": " << motion.frames.size() << " frames, " << contacts.footsteps.size()
            << " footsteps, " << motion.events.size() << " events -> "
            << (dir / "frames.csv").string() << ", footsteps.csv, support.csv, "
            << "events.csv\n";
  return kOk;
}

int exportPlan(const Json& doc, const ExportArgs& args) {
  const Plan plan = parsePlan(doc, args.file);
  checkWritable(args.out);
  writeFileAtomically(args.out, planCsv(plan));
  std::size_t samples = 0;
  for (const PlanSegment& s : plan.segments) samples += s.samples.size();
  std::cout << args.file << ": " << plan.segments.size() << " segments, " << samples
            << " samples -> " << args.out << "\n";
  return kOk;
}

int exportTrace(const Json& doc, const ExportArgs& args) {
  const TraceFile trace = parseTrace(doc, args.file);
  const std::size_t count =
      args.events < 0 ? trace.events.size() : static_cast<std::size_t>(args.events);
  checkWritable(args.out);
  writeFileAtomically(args.out, roadmapGraphMl(trace.header, trace.events, count));
  std::cout << args.file << ": the roadmaps after " << std::min(count, trace.events.size())
            << " of " << trace.events.size() << " events -> " << args.out << "\n";
  return kOk;
}

int runExport(const ExportArgs& args) {
  try {
    const Json doc = parseJsonFile(args.file);
    const JsonReader root(doc, args.file);
    root.expectObject();
    if (!root.has("format")) root.fail("missing \"format\": expected a motion, a plan or a trace");
    const std::string format = root.at("format").string();
    if (format == kTraceFormat) return exportTrace(doc, args);
    if (args.events >= 0)
      throw InputError("--events: only a trace has events; " + args.file + " is a \"" + format +
                       "\" file");
    if (format == kMotionFormat) return exportMotion(doc, args);
    if (format == kPlanFormat) return exportPlan(doc, args);
    root.at("format").fail("cannot export a \"" + format + "\" file: expected \"" + kMotionFormat +
                           "\", \"" + kPlanFormat + "\" or \"" + kTraceFormat + "\"");
  } catch (const InputError& e) {
    std::cerr << e.what() << "\n";
  }
  return kBadInput;
}

}  // namespace

void addExportCommand(CLI::App& app, CommandRun& run) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* sub = app.add_subcommand(
      "export",
      "Write a motion, a plan or a trace in formats other tools read (docs/formats.md): a "
      "motion as CSV tables into a folder (frames.csv, footsteps.csv, support.csv, events.csv; "
      "the soles from the motion's robot model), a plan as one CSV file, a trace's roadmaps as "
      "GraphML (networkx, Gephi, yEd). Exit 0 written, 2 bad input");
  sub->add_option("FILE", args->file, "pivot-motion/1, pivot-plan/1 or pivot-trace/1 file")
      ->required();
  sub->add_option("--out", args->out,
                  "folder for a motion's tables; the CSV file for a plan; the GraphML file for "
                  "a trace")
      ->required();
  sub->add_option("--events", args->events,
                  "traces: the roadmaps as they stood after this many events (default: all)")
      ->check(integerIn(0, std::numeric_limits<long long>::max()));
  sub->callback([&run, args] { run = [args] { return runExport(*args); }; });
}

}  // namespace pivot::app
