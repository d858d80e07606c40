aubs_add_bench(bench_studio bench_studio.cpp LIBS aubs_widgets)
aubs_add_bench(bench_dataset bench_dataset.cpp ../io/generated_files.cpp LIBS aubs_widgets)
