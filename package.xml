<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>rnsim</name>
  <version>0.1.0</version>
  <description>Reactionless control of free-floating space robots: planar free-floating
    multibody dynamics, reaction null-space controllers, CVODE integration, URDF robots
    and YAML phase plans.</description>
  <maintainer email="rnsim@users.noreply.github.com">rnsim authors</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>cmake</buildtool_depend>

  <depend>eigen</depend>
  <depend>libsundials-dev</depend>
  <depend>urdfdom</depend>
  <depend>yaml-cpp</depend>
  <build_depend>libcli11-dev</build_depend>

  <test_depend>gtest</test_depend>
  <test_depend>benchmark</test_depend>
  <test_depend>python3-matplotlib</test_depend>
  <test_depend>python3-numpy</test_depend>

  <export>
    <build_type>cmake</build_type>
  </export>
</package>
