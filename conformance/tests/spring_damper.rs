fmu_conformance::suite!(spring_damper);
