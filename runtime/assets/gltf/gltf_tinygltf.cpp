// tinygltf's implementation, compiled once into facet::gltf. Its configuration
// (TINYGLTF_NO_FS, TINYGLTF_NO_STB_IMAGE, ...) is set for every file of the
// library in CMakeLists.txt, since its inline code differs with it.
#define TINYGLTF_IMPLEMENTATION
// tinygltf 2.7.0 writes files with std::ofstream even under TINYGLTF_NO_FS.
#include <fstream>

#include <tiny_gltf.h>
