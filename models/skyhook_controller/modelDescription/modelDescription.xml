<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SkyhookController" guid="{61651bab-d15c-53d9-7a63-610a27e67904}" description="Semi-active skyhook control of a BS-EHSA: the load resistance that realises the skyhook damping where it is dissipative" author="BS-EHSA project" version="0.1.0" generationTool="fmu_framework 0.1.0" generationDateAndTime="2026-12-16T00:00:00Z" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SkyhookController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="N.s.Ohm/m">
      <BaseUnit kg="2" m="2" s="-4" A="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Ohm">
      <BaseUnit kg="1" m="2" s="-3" A="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error, with the reason"/>
    <Category name="logStatusWarning" description="Calls that return fmi2Warning, with the reason"/>
    <Category name="logCalls" description="Every FMI call with its arguments (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="2" tolerance="0.0000000001" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="c_sky" valueReference="0" description="Skyhook damping coefficient: the body force sought is -c_sky v_body" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="K" valueReference="1" description="The harvester's c_eq (R_int + R_load), constant in R_load: k_e k_t k_g^2 eta_g^2 / (d eta_b)^2 (Eq. 8; 34836 for Table 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s.Ohm/m" start="34835.86" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_int" valueReference="2" description="The harvester's internal resistance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="10.2" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_min" valueReference="3" description="Smallest load resistance (most damping)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="10" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_max" valueReference="4" description="Largest load resistance (least damping); used where the skyhook force is not dissipative" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ohm" start="490" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_body" valueReference="5" description="Absolute velocity of the body corner above the strut (FullCarRide.v_body_*)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_stroke" valueReference="6" description="Stroke velocity, body minus hub (the harvester's v, or FullCarRide.v_stroke_*)" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="R_load" valueReference="7" description="Load resistance for the harvester (connect to BallScrewEHSA.R_load), held over the next step" causality="output" variability="discrete" initial="calculated">
      <Real unit="Ohm"/>
    </ScalarVariable>
    <ScalarVariable name="c_des" valueReference="8" description="Damping the skyhook law asks for, c_sky v_body / v_stroke where dissipative, else 0" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="c_strut" valueReference="9" description="Damping the harvester gives at R_load, K / (R_int + R_load)" causality="output" variability="discrete" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies="6 7"/>
      <Unknown index="9" dependencies="6 7"/>
      <Unknown index="10" dependencies="6 7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
