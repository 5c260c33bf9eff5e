fmu_conformance::suite!(quarter_car_road);
