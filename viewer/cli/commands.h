// wedgeview's two commands, each in its own file as lutgen's and meshprep's are:
// view.cpp renders a scene (a window, or headless with dumps, metrics and a report), and
// bench.cpp runs `wedgeview bench`. The options both take are parsed here alike.
#pragma once

#include <string>

#include "formats/aabb.h"
#include "viewer/camera.h"
#include "viewer/render.h"

namespace wedge::viewer::cli {

/// `wedgeview SCENE.glb [options]`: parses argv and runs; returns the exit code.
int view_main(int argc, char** argv);

/// `wedgeview bench SCENE.glb -o DIR [options]`, argv[1] being "bench"; returns the exit
/// code.
int bench_main(int argc, char** argv);

/// --size WIDTHxHEIGHT into `render`'s width and height. Throws UsageError for anything
/// but two integers 1 to 8192.
void parse_size(const std::string& text, RenderOptions& render);

/// The camera of a run: the default view of `bounds`, then --camera "ex,ey,ez,tx,ty,tz"
/// (eye and target, metres; empty for none) and --fov (vertical degrees; 0 for none) over
/// it. Throws UsageError for a malformed --camera.
Camera camera_for(const Aabb& bounds, const std::string& eye_target, double fov);

}  // namespace wedge::viewer::cli
