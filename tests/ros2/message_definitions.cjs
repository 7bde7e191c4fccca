// The ROS 2 message definitions a subscriber needs, in the concatenated form of ROS 2 tools (the
// type's own fields, then each type it uses after a "MSG:" line), written from
// ros2/common_interfaces and rcl_interfaces (Humble to Rolling agree on these); momentum_msgs' from
// its own package (idl/momentum_msgs), with an action's service and feedback types derived from its
// .action file as rosidl does.
"use strict";
const fs = require("fs");
const path = require("path");

const fields = {
  "builtin_interfaces/Time": "int32 sec\nuint32 nanosec",
  "builtin_interfaces/Duration": "int32 sec\nuint32 nanosec",
  "std_msgs/Header": "builtin_interfaces/Time stamp\nstring frame_id",
  "std_msgs/String": "string data",
  "geometry_msgs/Vector3": "float64 x\nfloat64 y\nfloat64 z",
  "geometry_msgs/Quaternion": "float64 x 0\nfloat64 y 0\nfloat64 z 0\nfloat64 w 1",
  "geometry_msgs/Transform": "geometry_msgs/Vector3 translation\ngeometry_msgs/Quaternion rotation",
  "geometry_msgs/Point": "float64 x\nfloat64 y\nfloat64 z",
  "geometry_msgs/Pose": "geometry_msgs/Point position\ngeometry_msgs/Quaternion orientation",
  "std_msgs/ColorRGBA": "float32 r\nfloat32 g\nfloat32 b\nfloat32 a",
  "sensor_msgs/CompressedImage": "std_msgs/Header header\nstring format\nuint8[] data",
  "visualization_msgs/UVCoordinate": "float32 u\nfloat32 v",
  "visualization_msgs/MeshFile": "string filename\nuint8[] data",
  "visualization_msgs/Marker":
    "std_msgs/Header header\nstring ns\nint32 id\nint32 type\nint32 action\ngeometry_msgs/Pose pose\n" +
    "geometry_msgs/Vector3 scale\nstd_msgs/ColorRGBA color\nbuiltin_interfaces/Duration lifetime\n" +
    "bool frame_locked\ngeometry_msgs/Point[] points\nstd_msgs/ColorRGBA[] colors\nstring texture_resource\n" +
    "sensor_msgs/CompressedImage texture\nvisualization_msgs/UVCoordinate[] uv_coordinates\nstring text\n" +
    "string mesh_resource\nvisualization_msgs/MeshFile mesh_file\nbool mesh_use_embedded_materials",
  "visualization_msgs/MarkerArray": "visualization_msgs/Marker[] markers",
  "geometry_msgs/Twist": "geometry_msgs/Vector3 linear\ngeometry_msgs/Vector3 angular",
  "geometry_msgs/TransformStamped":
    "std_msgs/Header header\nstring child_frame_id\ngeometry_msgs/Transform transform",
  "tf2_msgs/TFMessage": "geometry_msgs/TransformStamped[] transforms",
  "sensor_msgs/JointState":
    "std_msgs/Header header\nstring[] name\nfloat64[] position\nfloat64[] velocity\nfloat64[] effort",
  "trajectory_msgs/JointTrajectoryPoint":
    "float64[] positions\nfloat64[] velocities\nfloat64[] accelerations\nfloat64[] effort\n" +
    "builtin_interfaces/Duration time_from_start",
  "trajectory_msgs/JointTrajectory":
    "std_msgs/Header header\nstring[] joint_names\ntrajectory_msgs/JointTrajectoryPoint[] points",
  "trajectory_msgs/MultiDOFJointTrajectoryPoint":
    "geometry_msgs/Transform[] transforms\ngeometry_msgs/Twist[] velocities\n" +
    "geometry_msgs/Twist[] accelerations\nbuiltin_interfaces/Duration time_from_start",
  "trajectory_msgs/MultiDOFJointTrajectory":
    "std_msgs/Header header\nstring[] joint_names\ntrajectory_msgs/MultiDOFJointTrajectoryPoint[] points",
  "unique_identifier_msgs/UUID": "uint8[16] uuid",
  "action_msgs/GoalInfo": "unique_identifier_msgs/UUID goal_id\nbuiltin_interfaces/Time stamp",
  "action_msgs/GoalStatus": "action_msgs/GoalInfo goal_info\nint8 status",
  "action_msgs/GoalStatusArray": "action_msgs/GoalStatus[] status_list",
  "action_msgs/srv/CancelGoal_Request": "action_msgs/GoalInfo goal_info",
  "action_msgs/srv/CancelGoal_Response": "int8 return_code\naction_msgs/GoalInfo[] goals_canceling",
};

// momentum_msgs/msg/*.msg, srv/*.srv and action/*.action, package-qualified (a type of the package named
// alone in a field gets the package's name, as rosidl resolves it).
function loadPackage(dir, pkg) {
  const qualify = (text) =>
    text
      .split("\n")
      .map((line) => {
        const code = line.replace(/#.*/, "").trim();
        if (code === "") return null;
        const [type, ...rest] = code.split(/\s+/);
        const base = type.replace(/\[.*\]$/, "");
        const isBuiltin = /^(bool|byte|char|float32|float64|u?int(8|16|32|64)|string|wstring)(<=\d+)?$/.test(base);
        const qualified = isBuiltin || base.includes("/") ? type : `${pkg}/${type}`;
        return [qualified, ...rest].join(" ");
      })
      .filter((line) => line !== null)
      .join("\n");
  for (const file of fs.readdirSync(path.join(dir, "msg"))) {
    fields[`${pkg}/${path.basename(file, ".msg")}`] = qualify(fs.readFileSync(path.join(dir, "msg", file), "utf8"));
  }
  for (const file of fs.readdirSync(path.join(dir, "srv"))) {
    const name = path.basename(file, ".srv");
    const [request, response] = fs.readFileSync(path.join(dir, "srv", file), "utf8").split(/^---$/m);
    fields[`${pkg}/srv/${name}_Request`] = qualify(request);
    fields[`${pkg}/srv/${name}_Response`] = qualify(response);
  }
  for (const file of fs.readdirSync(path.join(dir, "action"))) {
    const name = path.basename(file, ".action");
    const [goal, result, feedback] = fs.readFileSync(path.join(dir, "action", file), "utf8").split(/^---$/m);
    const own = `${pkg}/action/${name}`;
    fields[`${own}_Goal`] = qualify(goal);
    fields[`${own}_Result`] = qualify(result);
    fields[`${own}_Feedback`] = qualify(feedback);
    fields[`${own}_SendGoal_Request`] = `unique_identifier_msgs/UUID goal_id\n${own}_Goal goal`;
    fields[`${own}_SendGoal_Response`] = "bool accepted\nbuiltin_interfaces/Time stamp";
    fields[`${own}_GetResult_Request`] = "unique_identifier_msgs/UUID goal_id";
    fields[`${own}_GetResult_Response`] = `int8 status\n${own}_Result result`;
    fields[`${own}_FeedbackMessage`] = `unique_identifier_msgs/UUID goal_id\n${own}_Feedback feedback`;
  }
}
loadPackage(path.join(__dirname, "..", "..", "idl", "momentum_msgs"), "momentum_msgs");

// Every type a type uses, depth first, each once.
function dependencies(type, seen) {
  for (const line of fields[type].split("\n")) {
    const used = line.split(" ")[0].replace(/\[.*\]$/, "");
    if (used in fields && !seen.includes(used)) {
      seen.push(used);
      dependencies(used, seen);
    }
  }
  return seen;
}

// "pkg/msg/Type" -> the concatenated definition.
function definitionOf(rosType) {
  const type = rosType.replace("/msg/", "/");
  if (!(type in fields) && type.split("/").length > 2) throw new Error(`no definition for ${rosType}`);
  if (!(type in fields)) throw new Error(`no definition for ${rosType}`);
  const separator = "\n" + "=".repeat(80) + "\n";
  return [fields[type], ...dependencies(type, []).map((t) => `MSG: ${t}\n${fields[t]}`)].join(separator);
}

module.exports = { definitionOf };
