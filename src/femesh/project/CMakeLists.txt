# project: the project file, building a project's mesh and model, exporting it.
femesh_layer(project
  build_project.cpp
  build_project_model.cpp
  ct_cell_arrays.cpp
  export_project.cpp
  meshing_keywords.cpp
  meshing_option_table.cpp
  project_description.cpp
  project_json.cpp)
