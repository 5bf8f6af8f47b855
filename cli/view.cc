#include "view.h"

#include "actpoly/scenario/trajectory_view.h"
#include "output_files.h"

namespace actpoly::cli {

int RunView(const ViewRequest& request, std::ostream& out) {
  const SceneView scene = FileScene(request.scenario);
  OutputFiles files(request.scenario);
  WriteSceneView(scene, files.Add(request.page, "the page"), request.three_js);
  files.Commit();
  out << "the 3-D view of " << request.scenario << " (" << scene.meshes.size() << " meshes";
  if (!scene.frames.empty()) out << ", " << scene.frames.size() << " frames";
  out << ") is in " << request.page << "\n";
  return 0;
}

}  // namespace actpoly::cli
