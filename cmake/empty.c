/* The installed eomsim: its main program is in libeomsim_main.a (cmake/install.cmake). */
typedef int eom_installed_eomsim;
