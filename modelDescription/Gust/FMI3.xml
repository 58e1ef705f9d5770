<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="3.0"
  modelName="Gust"
  instantiationToken="{659ee9fe-43c0-150e-918b-e09ed858ac93}"
  description="Vertical gust velocity at the wing: sharp-edged, 1-cosine, or Dryden or von Karman turbulence from seeded white noise on a fixed grid"
  author="AeroelasticWing contributors"
  version="0.1.0"
  copyright="AeroelasticWing contributors"
  license="MIT OR Apache-2.0"
  generationTool="fmi-tandem 0.1.0"
  variableNamingConvention="flat">
  <CoSimulation
    modelIdentifier="Gust"
    canHandleVariableCommunicationStepSize="true"
    maxOutputDerivativeOrder="0"
    canGetAndSetFMUState="true"
    canSerializeFMUState="true"
    providesDirectionalDerivatives="false"
    providesAdjointDerivatives="false"
    providesPerElementDependencies="false"
    hasEventMode="false"
    providesIntermediateUpdate="false"
    mightReturnEarlyFromDoStep="false"
    canReturnEarlyAfterIntermediateUpdate="false"
    providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="s" unit="s"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m" unit="m"/>
    <EnumerationType name="GustKind" description="Kind of gust">
      <Item name="none" value="1" description="no gust, w_gust = 0"/>
      <Item name="sharp_edged" value="2" description="w_gust = U_ds from t_start on"/>
      <Item name="one_minus_cosine" value="3" description="w_gust = U_ds/2 (1 - cos(pi s_gust / H)) for 0 &lt;= s_gust &lt;= 2H, else 0"/>
      <Item name="dryden" value="4" description="Dryden turbulence of intensity sigma_w and scale length L_w"/>
      <Item name="von_karman" value="5" description="von Karman turbulence of intensity sigma_w and scale length L_w (MIL-HDBK-1797's rational filter)"/>
    </EnumerationType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Life-cycle events: entering and leaving initialization, termination, reset, FMU state save and restore"/>
    <Category name="logStatusWarning" description="Warnings: nothing (the gust generator has no warnings)"/>
    <Category name="logStatusDiscard" description="Steps not taken (Discard): the instance stays at the last successful time, and the reason says whether retrying can help"/>
    <Category name="logStatusError" description="Errors: illegal calls, bad values, invalid parameters, failed steps"/>
    <Category name="logAll" description="Every message"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="65535" description="Simulation time" causality="independent" variability="continuous" declaredType="s"/>
    <Float64 name="V_inf" valueReference="0" description="Airspeed, &gt;= 0: connect the tunnel's V_inf (gusts are defined in space)" causality="input" variability="continuous" declaredType="m/s" start="15" min="0"/>
    <Float64 name="w_gust" valueReference="1" description="Vertical gust velocity at the wing, positive up: connect to the wing's w_gust" causality="output" variability="continuous" initial="calculated" declaredType="m/s"/>
    <Float64 name="s_gust" valueReference="2" description="Penetration distance, the integral of V_inf from t_start (0 before)" causality="output" variability="continuous" initial="calculated" declaredType="m"/>
    <Enumeration name="kind" valueReference="3" description="Gust: none = 1, sharp_edged = 2, one_minus_cosine = 3, dryden = 4, von_karman = 5" causality="parameter" variability="fixed" initial="exact" declaredType="GustKind" start="3"/>
    <Float64 name="t_start" valueReference="4" description="When the wing enters the gust (from the start of the run), &gt;= 0" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="1" min="0"/>
    <Float64 name="U_ds" valueReference="5" description="Design gust velocity of the 1-cosine gust, velocity of the sharp-edged gust (positive up)" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="1"/>
    <Float64 name="H" valueReference="6" description="Gradient distance of the 1-cosine gust (half its length), &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="3" min="0"/>
    <Float64 name="sigma_w" valueReference="7" description="Turbulence intensity, the standard deviation of w_gust, &gt;= 0" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" start="0.1" min="0"/>
    <Float64 name="L_w" valueReference="8" description="Turbulence scale length, &gt; 0" causality="parameter" variability="fixed" initial="exact" declaredType="m" start="2" min="0"/>
    <Float64 name="seed" valueReference="9" description="Seed of the turbulence's white noise, an integer from 0 to 2^53 - 1" causality="parameter" variability="fixed" initial="exact" start="1" min="0" max="9007199254740991"/>
    <Float64 name="dt_noise" valueReference="10" description="Step of the turbulence's fixed time grid, &gt; 0: w_gust holds the filter's output at the last grid point" causality="parameter" variability="fixed" initial="exact" declaredType="s" start="0.001" min="0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <InitialUnknown valueReference="1" dependencies=""/>
    <InitialUnknown valueReference="2" dependencies=""/>
  </ModelStructure>
</fmiModelDescription>
