// Writes a chain of N links as URDF (revolute joints about x, y, z in turn, 0.1 m apart, 0.5 kg per
// link) and a task holding the tip still in six directions: the input of the deep-chain CLI test.
// Usage: make_chain N ROBOT.urdf TASK.json

#include <cstdio>
#include <cstdlib>
#include <fstream>

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: make_chain N ROBOT.urdf TASK.json\n");
    return 2;
  }
  const long n = std::strtol(argv[1], nullptr, 10);
  std::ofstream urdf(argv[2]);
  urdf << "<robot name=\"chain\">\n<link name=\"link_0\"/>\n";
  const char* axes[3] = {"1 0 0", "0 1 0", "0 0 1"};
  for (long k = 1; k <= n; ++k) {
    urdf << "<link name=\"link_" << k << "\"><inertial><origin xyz=\"0.05 0 0\"/><mass value=\"0.5\"/>"
         << "<inertia ixx=\"0.02\" ixy=\"0\" ixz=\"0\" iyy=\"0.03\" iyz=\"0\" izz=\"0.04\"/></inertial></link>\n"
         << "<joint name=\"joint_" << k << "\" type=\"continuous\"><parent link=\"link_" << k - 1
         << "\"/><child link=\"link_" << k << "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"" << axes[k % 3]
         << "\"/></joint>\n";
  }
  urdf << "</robot>\n";
  std::ofstream task(argv[3]);
  task << "{\"_comment\": \"hold the tip of the " << n << "-link chain still\",\n \"constraints\": [{\"link\": \"link_" << n
       << "\", \"frame\": \"base_aligned\",\n   \"directions\": [[1,0,0,0,0,0], [0,1,0,0,0,0], [0,0,1,0,0,0], "
          "[0,0,0,1,0,0], [0,0,0,0,1,0], [0,0,0,0,0,1]],\n   \"acceleration_energy\": [0, 0, 0, 0, 0, 0]}]}\n";
  return urdf && task ? 0 : 1;
}
