# Tests of use from other projects: install, find_package, subprojects, Python, reports.
