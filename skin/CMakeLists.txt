# The skin: sampling, repulsion, ball pivoting, hole closing, volume search, checks, export,
# and the worker that keeps it live.
find_package(OpenMesh REQUIRED)
find_package(nanoflann QUIET)
find_package(Qt6 REQUIRED COMPONENTS Core Concurrent)
find_package(Threads REQUIRED)

add_library(nereid_skin STATIC
    ballpivoting.cpp ballpivoting.h
    buildskin.cpp buildskin.h
    coveredvertices.cpp coveredvertices.h
    densegrid.cpp densegrid.h
    edgetable.h
    faceplane.cpp faceplane.h
    facegrid.cpp facegrid.h
    vertexedgemap.h
    vertexfaces.h
    holeclosing.cpp holeclosing.h
    meshchecks.cpp meshchecks.h
    meshexport.cpp meshexport.h
    meshrefine.cpp meshrefine.h
    meshrepair.cpp meshrepair.h
    slivercollapse.cpp slivercollapse.h
    triangleangle.h
    trimeshbuild.cpp trimeshbuild.h
    trianglepoint.h
    meshverify.cpp meshverify.h
    neighbourlists.cpp neighbourlists.h
    parallel.h
    pointindex.h
    poseinput.cpp poseinput.h
    repulsion.cpp repulsion.h
    sampling.cpp sampling.h
    skininput.h
    skinmesh.h
    skinscheduler.cpp skinscheduler.h
    solid.cpp solid.h
    solidvolume.cpp solidvolume.h
    standoff.cpp standoff.h
    unionfind.h
    volumesearch.cpp volumesearch.h
    workerpool.cpp workerpool.h
)
target_link_libraries(nereid_skin PUBLIC nereid_options nereid_model Qt6::Core Qt6::Concurrent Eigen3::Eigen
                      OpenMeshCore Threads::Threads)
if(TARGET nanoflann::nanoflann)
    target_link_libraries(nereid_skin PUBLIC nanoflann::nanoflann)
endif()
# OpenMesh's headers are not warning-clean under -Wpedantic: treat them as system headers.
get_target_property(_openmesh_includes OpenMeshCore INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(nereid_skin SYSTEM PUBLIC ${_openmesh_includes})
target_compile_definitions(nereid_skin PUBLIC _USE_MATH_DEFINES)
