# Tests of libs/caseio: dictionaries, time names and selections, case directories and atomic
# writes, the command line, tables. Run with `ctest -L caseio`.
dem_add_test(caseio DictionaryRead dem::caseio)
dem_add_test(caseio DictionaryErrors dem::caseio)
dem_add_test(caseio DictionaryWrite dem::caseio)
dem_add_test(caseio TimeNames dem::caseio)
dem_add_test(caseio CaseDirectoryTimes dem::caseio)
dem_add_test(caseio AtomicWrites dem::caseio)
dem_add_test(caseio CommandLine dem::caseio)
dem_add_test(caseio Tables dem::caseio)
dem_add_test(caseio DictionaryEdit dem::caseio)
