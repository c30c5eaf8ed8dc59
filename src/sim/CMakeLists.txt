# quadfuzz::sim -- the body and its world: ODE (double precision) built from URDF (urdfdom).
# Depends on none of the controller modules (core: the capped file read).
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(QF_ODE REQUIRED IMPORTED_TARGET GLOBAL ode)
find_package(urdfdom REQUIRED)
qf_add_module(sim SOURCES robot_description.cpp world.cpp camera.cpp
              DEPS quadfuzz::core Eigen3::Eigen PkgConfig::QF_ODE PRIVATE_DEPS urdfdom::urdfdom_model)
