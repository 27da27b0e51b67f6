// WriteInspectionJson.
#include <manipopt/solver/io/inspection_json.h>

#include <manipopt/solver/io/json_writer.h>

namespace manipopt {

void WriteInspectionJson(const Inspection& r, const RobotModel& model,
                         const CollisionInspection* collision, std::ostream& out) {
  JsonWriter json(out);
  json.BeginObject();
  json.Key("q").Array(r.q);
  json.Key("within_limits").Value(r.within_limits);
  json.Key("tip_position").Array(r.tip_position);
  json.Key("tip_quaternion_xyzw").Array(r.tip_orientation.coeffs());
  json.Key("manipulability").BeginObject();
  json.Key("all").Value(r.manipulability_all);
  json.Key("translational").Value(r.manipulability_translational);
  json.Key("rotational").Value(r.manipulability_rotational);
  json.EndObject();
  json.Key("singular_values").Array(r.singular_values);
  json.Key("inverse_condition").Value(r.inverse_condition);
  json.Key("jacobian").BeginArray();
  for (int i = 0; i < 6; ++i) json.Array(r.jacobian.row(i));
  json.EndArray();
  json.Key("manipulability_gradient").Array(r.manipulability_gradient);
  // null where the motion is impossible (the direction leaves the range of J).
  json.Key("joint_speed_for_1cm_per_s").Array(r.joint_speed_for_1cm_per_s);
  if (collision) {
    const CollisionScene& scene = collision->scene;
    json.Key("collision_bodies").BeginArray();
    for (const RobotBody& body : scene.bodies) {
      const Shape& shape = body.geometry.shape;
      json.BeginObject().Key("name").Value(body.name);
      json.Key("link").Value(model.links()[body.link].name);
      json.Key("shape").Value(std::string(ToString(shape.kind)));
      json.Key("radius").Value(shape.radius).Key("length").Value(shape.length);
      json.Key("position").Array(body.origin.translation());
      json.Key("quaternion_xyzw").Array(Eigen::Quaterniond(body.origin.linear()).coeffs());
      json.EndObject();
    }
    json.EndArray();
    // Each link's meshes and how its fitted bodies cover them.
    json.Key("collision_meshes").BeginArray();
    for (size_t l = 0; collision->geometry && l < collision->geometry->links.size(); ++l) {
      const LinkGeometry& geometry = collision->geometry->links[l];
      if (geometry.meshes.empty()) continue;
      json.BeginObject().Key("link").Value(model.links()[l].name);
      json.Key("meshes").BeginArray();
      for (const LinkMesh& mesh : geometry.meshes) {
        json.BeginObject().Key("uri").Value(mesh.uri).Key("path").Value(mesh.path);
        json.Key("vertices").Value(static_cast<double>(mesh.mesh->vertices.size()));
        json.Key("triangles").Value(static_cast<double>(mesh.mesh->triangles.size()));
        json.EndObject();
      }
      json.EndArray();
      const BodyFit& fit = geometry.fit;
      json.Key("fitted_bodies").Value(static_cast<double>(fit.bodies.size()));
      json.Key("max_vertex_outside").Value(fit.max_outside);
      json.Key("mesh_volume").Value(fit.mesh_volume);
      json.Key("mesh_closed").Value(fit.mesh_closed);
      json.Key("bodies_volume").Value(fit.bodies_volume);
      json.Key("volume_ratio").Value(fit.volume_ratio());
      json.EndObject();
    }
    json.EndArray();
    json.Key("self_collision_pairs").BeginArray();
    for (const auto& [a, b] : collision->self_pairs) json.BeginArray().Value(a).Value(b).EndArray();
    json.EndArray();
    json.Key("skipped_collision_geometry").BeginArray();
    for (const auto& [link, why] : collision->skipped) {
      json.BeginObject().Key("link").Value(link).Key("reason").Value(why).EndObject();
    }
    json.EndArray();
    json.Key("signed_distances").BeginArray();
    const size_t obstacles = scene.obstacles.size();
    for (size_t b = 0; b < scene.bodies.size(); ++b) {
      for (size_t o = 0; o < obstacles; ++o) {
        json.BeginObject().Key("body").Value(scene.bodies[b].name);
        json.Key("obstacle").Value(scene.obstacles[o].name);
        json.Key("distance").Value(collision->distances[b * obstacles + o]).EndObject();
      }
    }
    json.EndArray();
  }
  json.EndObject();
}

}  // namespace manipopt
