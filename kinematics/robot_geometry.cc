// Reads the links' <collision> and <visual> elements of a URDF into RobotGeometry: primitives as
// bodies, meshes loaded and fitted with bodies (kinematics/body_fit.h), visuals for drawing.
#include <manipopt/kinematics/robot_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>

#include <manipopt/core/error.h>
#include <manipopt/core/text_file.h>
#include <manipopt/kinematics/robot_model.h>
#include <manipopt/kinematics/urdf_document.h>

namespace manipopt {
namespace {

// The <collision> (or <visual>: `element_kind`) mesh of a link, found, read and put in the link
// frame.
LinkMesh ReadLinkMesh(const urdf::Link& link, const urdf::Mesh& mesh,
                      const Eigen::Isometry3d& origin, int line, const std::string& source,
                      const GeometryOptions& options, const char* element_kind = "collision") {
  LinkMesh loaded;
  loaded.uri = mesh.filename;
  loaded.line = line;
  const std::string element = std::string("<") + element_kind + "> mesh '" + mesh.filename + "'";
  const Eigen::Vector3d scale(mesh.scale.x, mesh.scale.y, mesh.scale.z);
  if (!scale.allFinite() || scale.cwiseAbs().minCoeff() < 1e-6 ||
      scale.cwiseAbs().maxCoeff() > 1e6) {
    throw Error(element + ": scale must be finite, 1e-6 to 1e6 in size", source, link.name, line);
  }
  std::string why;
  const std::string base_dir = std::filesystem::path(source).parent_path().string();
  loaded.path = ResolveUri(mesh.filename, base_dir, options.packages, &why);
  if (loaded.path.empty()) throw Error(element + ": " + why, source, link.name, line);
  try {
    loaded.mesh =
        std::make_shared<const TriangleMesh>(ReadMesh(loaded.path).Transformed(origin, scale));
  } catch (const Error& e) {
    throw Error(element + ": " + e.what(), source, link.name, line);
  }
  for (const Eigen::Vector3d& v : loaded.mesh->vertices) {
    if (v.cwiseAbs().maxCoeff() > kMaxUrdfLength) {
      throw Error(element + ": a vertex is more than 1e3 m from the link frame (units?)", source,
                  link.name, line);
    }
  }
  return loaded;
}

// The link's <visual> elements, for drawing. One that cannot be loaded (a missing mesh, a bad
// size, the triangle budget spent) is described in geometry->visuals_skipped, never an error:
// the robot plans the same without it.
void ReadVisuals(const urdf::Link& link, const std::string& source, const std::string& xml,
                 const GeometryOptions& options, long* triangles, LinkGeometry* geometry) {
  const int line = LineOfElement(xml, "link", link.name);
  const std::string where = " (link '" + link.name + "' at line " + std::to_string(line) + ")";
  for (const urdf::VisualSharedPtr& visual : link.visual_array) {
    if (!visual || !visual->geometry) continue;
    LinkVisual drawn;
    drawn.origin = ToIsometry(visual->origin);
    if (visual->material) {
      const urdf::Color& c = visual->material->color;
      const Eigen::Vector4d rgba(c.r, c.g, c.b, c.a);
      if (rgba.allFinite() && rgba.minCoeff() >= 0.0 && rgba.maxCoeff() <= 1.0) drawn.rgba = rgba;
    }
    const urdf::Geometry& g = *visual->geometry;
    switch (g.type) {
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        drawn.kind = LinkVisual::Kind::kBox;
        drawn.size << d.x, d.y, d.z;
        break;
      }
      case urdf::Geometry::CYLINDER:
        drawn.kind = LinkVisual::Kind::kCylinder;
        drawn.radius = static_cast<const urdf::Cylinder&>(g).radius;
        drawn.length = static_cast<const urdf::Cylinder&>(g).length;
        break;
      case urdf::Geometry::SPHERE:
        drawn.kind = LinkVisual::Kind::kSphere;
        drawn.radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::MESH: {
        const auto& mesh = static_cast<const urdf::Mesh&>(g);
        try {
          LinkMesh loaded = ReadLinkMesh(link, mesh, drawn.origin, line, source, options, "visual");
          const long count = static_cast<long>(loaded.mesh->triangles.size());
          if (*triangles + count > options.max_visual_triangles) {
            geometry->visuals_skipped.push_back(
                "visual mesh '" + mesh.filename + "'" + where + ": over the viewer's budget of " +
                std::to_string(options.max_visual_triangles) + " triangles");
            continue;
          }
          *triangles += count;
          drawn.kind = LinkVisual::Kind::kMesh;
          drawn.mesh = loaded.mesh;
          drawn.origin = Eigen::Isometry3d::Identity();
        } catch (const Error& e) {
          geometry->visuals_skipped.push_back(e.message() + where);
          continue;
        }
        break;
      }
      default:
        geometry->visuals_skipped.push_back("a visual of an unsupported geometry type" + where);
        continue;
    }
    const double extent = std::max({drawn.size.maxCoeff(), drawn.radius, drawn.length});
    if (!IsPhysical(drawn.origin) || !std::isfinite(extent) || extent > kMaxUrdfLength ||
        drawn.size.minCoeff() < 0.0 || drawn.radius < 0.0 || drawn.length < 0.0 ||
        (drawn.kind != LinkVisual::Kind::kMesh && !(extent > 0.0))) {
      geometry->visuals_skipped.push_back("a visual of no size, or more than 1e3 m" + where);
      continue;
    }
    geometry->visuals.push_back(drawn);
  }
}

// The link's URDF collision elements as robot bodies (see CollisionPrimitive) and its meshes
// with the bodies fitted to them; elements that give none are described in geometry->skipped.
void ReadCollisions(const urdf::Link& link, const std::string& source, const std::string& xml,
                    const GeometryOptions& options, LinkGeometry* geometry) {
  std::vector<CollisionPrimitive>& bodies = geometry->collisions;
  std::vector<std::string>* skipped = &geometry->skipped;
  const int line = LineOfElement(xml, "link", link.name);
  for (const urdf::CollisionSharedPtr& collision : link.collision_array) {
    if (!collision) continue;
    if (!collision->geometry) {
      skipped->push_back("a <collision> element without geometry (link at line " +
                         std::to_string(line) + ")");
      continue;
    }
    CollisionPrimitive body;
    body.origin = ToIsometry(collision->origin);
    const urdf::Geometry& g = *collision->geometry;
    double radius = 0.0, length = 0.0;
    switch (g.type) {
      case urdf::Geometry::SPHERE:
        radius = static_cast<const urdf::Sphere&>(g).radius;
        break;
      case urdf::Geometry::CYLINDER:
        radius = static_cast<const urdf::Cylinder&>(g).radius;
        length = static_cast<const urdf::Cylinder&>(g).length;
        break;
      case urdf::Geometry::BOX: {
        const urdf::Vector3& d = static_cast<const urdf::Box&>(g).dim;
        Eigen::Vector3d size(d.x, d.y, d.z);
        int longest = 0;
        size.maxCoeff(&longest);
        // The capsule's axis is z: turn the box's longest side onto it.
        body.origin = body.origin * Eigen::Quaterniond::FromTwoVectors(
                                        Eigen::Vector3d::UnitZ(), Eigen::Vector3d::Unit(longest));
        length = size[longest];
        size[longest] = 0.0;
        radius = 0.5 * size.norm();
        break;
      }
      case urdf::Geometry::MESH:
        if (options.load_meshes &&
            std::find(options.ignore_links.begin(), options.ignore_links.end(), link.name) ==
                options.ignore_links.end()) {
          geometry->meshes.push_back(ReadLinkMesh(link, static_cast<const urdf::Mesh&>(g),
                                                  body.origin, line, source, options));
        } else {
          skipped->push_back("mesh '" + static_cast<const urdf::Mesh&>(g).filename +
                             "' (link at line " + std::to_string(line) + "): not loaded");
        }
        continue;
      default:
        skipped->push_back("an unsupported geometry type (link at line " + std::to_string(line) +
                           ")");
        continue;
    }
    if (!IsPhysical(body.origin) || !std::isfinite(radius) || !std::isfinite(length) ||
        radius <= 0.0 || length < 0.0 || radius > kMaxUrdfLength || length > kMaxUrdfLength) {
      throw Error(
          "collision geometry must have a positive size of at most 1e3 m, at most 1e3 m "
          "from the link frame",
          source, link.name, line);
    }
    body.shape =
        g.type == urdf::Geometry::SPHERE ? Shape::Sphere(radius) : Shape::Capsule(radius, length);
    bodies.push_back(body);
  }
  if (geometry->meshes.empty()) return;
  // One fit over all the link's meshes: housings of one link often come as several files.
  TriangleMesh all;
  for (const LinkMesh& m : geometry->meshes) {
    const int offset = static_cast<int>(all.vertices.size());
    all.vertices.insert(all.vertices.end(), m.mesh->vertices.begin(), m.mesh->vertices.end());
    for (std::array<int, 3> t : m.mesh->triangles) {
      for (int& v : t) v += offset;
      all.triangles.push_back(t);
    }
  }
  geometry->fit = FitBodies(all, options.fit);
  for (const FittedBody& fitted : geometry->fit.bodies) {
    CollisionPrimitive body;
    body.shape = fitted.shape;
    body.origin = fitted.origin;
    body.fitted = true;
    bodies.push_back(body);
  }
}

}  // namespace

RobotGeometry RobotGeometry::FromUrdfFile(const RobotModel& model, const std::string& path,
                                          const GeometryOptions& options) {
  return FromUrdfString(model, ReadTextFile(path, "URDF"), path, options);
}

RobotGeometry RobotGeometry::FromUrdfString(const RobotModel& model, const std::string& xml,
                                            const std::string& source,
                                            const GeometryOptions& options) {
  const UrdfDocument document(xml, source);
  RobotGeometry geometry;
  long visual_triangles = 0;  // the visual meshes' share of options.max_visual_triangles
  for (const Link& link : model.links()) {
    const urdf::LinkConstSharedPtr urdf_link = document.model().getLink(link.name);
    if (!urdf_link) {
      throw Error("the URDF has no link '" + link.name + "' of the robot model '" + model.name() +
                      "' (read the geometry from the URDF the model was read from)",
                  source);
    }
    LinkGeometry& read = geometry.links.emplace_back();
    ReadCollisions(*urdf_link, source, xml, options, &read);
    if (options.load_visuals) {
      ReadVisuals(*urdf_link, source, xml, options, &visual_triangles, &read);
    }
  }
  return geometry;
}

RobotGeometry RobotGeometry::None(const RobotModel& model) {
  RobotGeometry geometry;
  geometry.links.resize(model.links().size());
  return geometry;
}

}  // namespace manipopt
