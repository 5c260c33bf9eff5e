<?xml version="1.0" encoding="utf-8"?>
<!-- The BS-EHSA as the suspension of a quarter car on a bump, for libcosim
     (Open Simulation Platform). FMU paths are relative to this file; build
     them with `cargo fmu`. Run with examples/cosim/run_libcosim.py. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.001</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="ehsa" source="../../target/fmu/BallScrewEHSA.fmu">
            <InitialValues>
                <InitialValue variable="A"><Real value="0.0"/></InitialValue>
                <InitialValue variable="m"><Real value="300.0"/></InitialValue>
                <InitialValue variable="k"><Real value="20000.0"/></InitialValue>
                <InitialValue variable="R_load"><Real value="10.0"/></InitialValue>
            </InitialValues>
        </Simulator>
        <Simulator name="wheel" source="../../target/fmu/QuarterCarRoad.fmu">
            <InitialValues>
                <InitialValue variable="road"><Integer value="1"/></InitialValue>
                <InitialValue variable="speed"><Real value="10.0"/></InitialValue>
                <InitialValue variable="bump_height"><Real value="0.05"/></InitialValue>
                <InitialValue variable="bump_length"><Real value="2.0"/></InitialValue>
                <InitialValue variable="bump_position"><Real value="5.0"/></InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="wheel" name="y_hub"/>
            <Variable simulator="ehsa" name="y_base"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="wheel" name="v_hub"/>
            <Variable simulator="ehsa" name="v_base"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="wheel" name="a_hub"/>
            <Variable simulator="ehsa" name="a_base"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ehsa" name="F_base"/>
            <Variable simulator="wheel" name="F_strut"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
