fmu_conformance::suite!(ballscrew_ehsa);
