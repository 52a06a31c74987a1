// The built-in algorithms, one line each: SWARMBUILD_ALGORITHM(namespace) registers
// swarmbuild::algorithms::<namespace>::algorithm(). A new algorithm is a folder under
// src/algorithms/ with that function, and one line here.
SWARMBUILD_ALGORITHM(communicative)
SWARMBUILD_ALGORITHM(inert)
SWARMBUILD_ALGORITHM(baseline)
