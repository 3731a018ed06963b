// qtree: task-and-motion planning for grasping a target from clutter.
#include "cli/commands.h"

int main(int argc, char** argv) { return qtree::cli::Run(argc, argv); }
