# Developer tools that are part of the project (C++); Python scripts beside them generate
# reference fixtures with numpy/scipy/torch and are never needed to build or test.
aubs_add_areas(avatar)
