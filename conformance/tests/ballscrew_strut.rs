fmu_conformance::suite!(ballscrew_strut);
