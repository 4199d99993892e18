<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <RetryUntilSuccessful num_atempts="3">
      <Probe label="x" colour="red"/>
    </RetryUntilSuccessful>
  </BehaviorTree>
</root>
