<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RigidRaceHost" guid="{5b0f2c8e-7d1a-4e3b-9c61-2f4a8d0e6b17}" description="The chapter's inner race + shaft (m_i, k_i, c_i, load) as a host model for BearingElement: bearing force in, journal motion out" generationTool="examples/rotor_coupling/build_host_fmu.py" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RigidRaceHost" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false"/>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="1.953125e-05"/>
  <ModelVariables>
    <ScalarVariable name="mass" valueReference="0" causality="parameter" variability="fixed" initial="exact"><Real start="1.507"/></ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="1" causality="parameter" variability="fixed" initial="exact"><Real start="147000"/></ScalarVariable>
    <ScalarVariable name="damping" valueReference="2" causality="parameter" variability="fixed" initial="exact"><Real start="1376.8"/></ScalarVariable>
    <ScalarVariable name="load.x" valueReference="3" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="load.y" valueReference="4" causality="parameter" variability="fixed" initial="exact"><Real start="50"/></ScalarVariable>
    <ScalarVariable name="x0" valueReference="5" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="y0" valueReference="6" causality="parameter" variability="fixed" initial="exact"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="fx" valueReference="7" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="fy" valueReference="8" causality="input" variability="continuous"><Real start="0"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="9" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="y" valueReference="10" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="vx" valueReference="11" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
    <ScalarVariable name="vy" valueReference="12" causality="output" variability="continuous" initial="calculated"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10" dependencies="6"/>
      <Unknown index="11" dependencies="7"/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
